//! The order of the exchange, as pure functions of the connection graph (no FMI here).
//!
//! - [`stages`]: connections in, stages out. Connection `j` must come after connection `i`
//!   when `j`'s source output depends directly (direct feedthrough) on `i`'s destination
//!   input; a stage holds connections that need nothing of each other. A cycle of such
//!   dependencies is an algebraic loop: the connections on one cycle are returned, in order.
//! - [`component_order`]: the order in which the sequential Gauss-Seidel scheme steps the
//!   components.

/// A connection between two components: `from` = (component, output), `to` = (component,
/// input), with outputs and inputs numbered by the caller (value references, say).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Link {
    /// Source: (component, output).
    pub from: (usize, u32),
    /// Destination: (component, input).
    pub to: (usize, u32),
}

/// Stages of connections (indices into `links`) such that every connection comes after the
/// ones its source output depends on; `depends(component, output, input)` tells whether the
/// output depends directly on that input of the same component. `Err` holds the connections
/// of one cycle (each feeding the next, the last feeding the first).
pub fn stages(
    links: &[Link],
    depends: impl Fn(usize, u32, u32) -> bool,
) -> Result<Vec<Vec<usize>>, Vec<usize>> {
    let n = links.len();
    // after[i] = connections that need connection i first.
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut indeg = vec![0usize; n];
    for (j, lj) in links.iter().enumerate() {
        for (i, li) in links.iter().enumerate() {
            if li.to.0 == lj.from.0 && depends(lj.from.0, lj.from.1, li.to.1) {
                after[i].push(j);
                indeg[j] += 1;
            }
        }
    }
    // Kahn's algorithm, one stage per round.
    let mut out = Vec::new();
    let mut ready: Vec<usize> = (0..n).filter(|e| indeg[*e] == 0).collect();
    let mut done = 0;
    while !ready.is_empty() {
        done += ready.len();
        let mut next = Vec::new();
        for &e in &ready {
            for &j in &after[e] {
                indeg[j] -= 1;
                if indeg[j] == 0 {
                    next.push(j);
                }
            }
        }
        out.push(std::mem::take(&mut ready));
        next.sort_unstable();
        ready = next;
    }
    if done == n {
        Ok(out)
    } else {
        Err(one_cycle(&after, &indeg))
    }
}

/// A cycle among the connections Kahn's algorithm could not place (`indeg > 0`): every such
/// connection has a predecessor that is also unplaced, so walking predecessors must repeat.
fn one_cycle(after: &[Vec<usize>], indeg: &[usize]) -> Vec<usize> {
    let n = after.len();
    let mut before: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, js) in after.iter().enumerate() {
        for &j in js {
            if indeg[i] > 0 {
                before[j].push(i);
            }
        }
    }
    let start = (0..n)
        .find(|e| indeg[*e] > 0)
        .expect("an unplaced connection");
    let mut path = vec![start];
    let mut seen = vec![usize::MAX; n];
    seen[start] = 0;
    loop {
        let cur = *path.last().expect("non-empty");
        let prev = before[cur][0];
        if seen[prev] != usize::MAX {
            let mut cycle: Vec<usize> = path[seen[prev]..].to_vec();
            cycle.reverse(); // from predecessor to successor: each feeds the next
            return cycle;
        }
        seen[prev] = path.len();
        path.push(prev);
    }
}

/// The stepping order of sequential Gauss-Seidel for `n` components: a topological order of
/// the component graph of `links` (a component after those that feed it), ties and cycles
/// resolved by the components' own order (the SSD's): when every remaining component waits
/// for another, the first remaining one goes next (its inputs from later ones are then a step
/// old).
pub fn component_order(n: usize, links: &[Link]) -> Vec<usize> {
    let mut waits: Vec<Vec<usize>> = vec![Vec::new(); n];
    for l in links {
        if l.from.0 != l.to.0 && !waits[l.to.0].contains(&l.from.0) {
            waits[l.to.0].push(l.from.0);
        }
    }
    let mut placed = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = (0..n)
            .find(|&c| !placed[c] && waits[c].iter().all(|&d| placed[d]))
            .or_else(|| (0..n).find(|&c| !placed[c]))
            .expect("a component left");
        placed[next] = true;
        order.push(next);
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    fn link(a: usize, y: u32, b: usize, u: u32) -> Link {
        Link {
            from: (a, y),
            to: (b, u),
        }
    }

    /// Every output depends on every input (the FMI default without ModelStructure).
    fn all(_: usize, _: u32, _: u32) -> bool {
        true
    }

    #[test]
    fn a_chain_is_one_connection_per_stage_in_flow_order() {
        // 2 -> 0 -> 1, listed out of order.
        let links = [link(0, 0, 1, 0), link(2, 0, 0, 0)];
        assert_eq!(stages(&links, all).unwrap(), vec![vec![1], vec![0]]);
    }

    #[test]
    fn outputs_without_feedthrough_need_no_order() {
        // A ring 0 -> 1 -> 0 where no output depends on an input: one stage, no loop.
        let links = [link(0, 0, 1, 0), link(1, 0, 0, 0)];
        assert_eq!(stages(&links, |_, _, _| false).unwrap(), vec![vec![0, 1]]);
    }

    #[test]
    fn the_triangle_controller_feedthrough_orders_plant_after_controller() {
        // trajectory(0).q_ref -> controller(1).q_ref; plant(2).q -> controller.q;
        // controller.tau -> plant.tau. tau (output 9) depends on both controller inputs, the
        // plant's q does not depend on tau.
        let links = [link(1, 9, 2, 5), link(0, 1, 1, 1), link(2, 3, 1, 3)];
        let dep = |c: usize, out: u32, _inp: u32| c == 1 && out == 9;
        assert_eq!(stages(&links, dep).unwrap(), vec![vec![1, 2], vec![0]]);
    }

    #[test]
    fn a_feedthrough_ring_is_named_as_one_cycle_in_flow_order() {
        // 0 -> 1 -> 2 -> 0 all feedthrough, plus 2 -> 3 downstream of the loop (not on it).
        let links = [
            link(1, 0, 2, 0),
            link(2, 0, 3, 0),
            link(0, 0, 1, 0),
            link(2, 0, 0, 0),
        ];
        let cycle = stages(&links, all).unwrap_err();
        assert_eq!(cycle.len(), 3, "{cycle:?}");
        assert!(
            !cycle.contains(&1),
            "the downstream connection is not on the loop"
        );
        for w in 0..3 {
            let (a, b) = (links[cycle[w]], links[cycle[(w + 1) % 3]]);
            assert_eq!(
                a.to.0, b.from.0,
                "{cycle:?}: each connection feeds the next"
            );
        }
    }

    #[test]
    fn the_gauss_seidel_order_follows_the_flow_and_breaks_cycles_by_document_order() {
        // 1 -> 0 -> 2 : order 1, 0, 2.
        assert_eq!(
            component_order(3, &[link(0, 0, 2, 0), link(1, 0, 0, 0)]),
            vec![1, 0, 2]
        );
        // trajectory(0) -> controller(1) <-> plant(2): 0, then the cycle from 1.
        let tri = [link(0, 0, 1, 0), link(2, 0, 1, 1), link(1, 0, 2, 0)];
        assert_eq!(component_order(3, &tri), vec![0, 1, 2]);
        // Unconnected components keep their order.
        assert_eq!(component_order(2, &[]), vec![0, 1]);
    }
}
