//! The plant core with a constant force, the nominal parameters (the PrrPlant FMU's start
//! values), as CSV on stdout (used by the fmpy test that compares PrrPlant.fmu with the core).
//!
//! usage: constant_force TAU1 TAU2 TAU3 STOP_TIME STEP
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|s| s.parse().expect("numbers"))
        .collect();
    let [t1, t2, t3, stop, h] = a[..] else {
        eprintln!("usage: constant_force TAU1 TAU2 TAU3 STOP_TIME STEP");
        std::process::exit(2);
    };
    let mut p =
        prr::Plant::new(prr::PlantParams::nominal()).expect("the nominal parameters are valid");
    println!("time,q_1,q_2,q_3,v_1,v_2,v_3,x,y,phi");
    let mut t = 0.0;
    let n = (stop / h).round() as usize;
    for k in 0..=n {
        let (q, v, x) = (p.q_measured(), p.v_measured(), p.pose());
        println!(
            "{t:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?}",
            q[0], q[1], q[2], v[0], v[1], v[2], x[0], x[1], x[2]
        );
        if k < n {
            p.step(t, h, [t1, t2, t3])
                .expect("the plant stays in its workspace");
            t += h;
        }
    }
}
