//! A fourth law, registered only in this crate's unit-test build (`#[cfg(test)] TestP` in the
//! registration line): written as a new law would be (its pure `ControlLaw`, its `TableLaw`
//! and `ModelLaw`), and driven through the model without any other change to it.

use fmu_core::model::Log;
use fmu_core::{Context, EnumItem, Model, Restored, Row, State, Store, VarType};

use super::{ALLOWED, ModelLaw, TableLaw, gain};
use crate::laws::law::{ControlLaw, Output, Valid};
use crate::laws::{LawError, Signals, saturate};
use crate::model::{SyncControllerN, Vr};

/// A proportional law `tau_i = Kq_i dq_i` (saturated at tau_max), with an error integral as
/// state that it only keeps (to show the state's layout).
pub struct TestP;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PParams<const N: usize> {
    kq: [f64; N],
    tau_max: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PState<const N: usize> {
    integral: [f64; N],
}

impl<const N: usize> Default for PState<N> {
    fn default() -> Self {
        Self { integral: [0.0; N] }
    }
}

impl<const N: usize> ControlLaw<N> for TestP {
    type Params = PParams<N>;
    type State = PState<N>;
    fn validate(p: PParams<N>) -> Result<Valid<PParams<N>>, LawError> {
        VALIDATIONS.with(|c| c.set(c.get() + 1));
        Valid::checked(p, |p| {
            match p.kq.iter().position(|k| !k.is_finite() || *k < 0.0) {
                Some(i) => Err(LawError::InvalidParameter {
                    name: "Kq",
                    joint: Some(i + 1),
                    value: p.kq[i],
                    requirement: "must be >= 0",
                }),
                None => Ok(()),
            }
        })
    }
    fn output(
        p: &Valid<PParams<N>>,
        _st: &PState<N>,
        x: &Signals<N>,
    ) -> Result<Output<N>, LawError> {
        let dq = x.position_error();
        let tau = saturate(
            std::array::from_fn(|i| p.get().kq[i] * dq[i]),
            p.get().tau_max,
        );
        Ok(Output {
            tau,
            diagnostics: Err(LawError::InvalidStep { h: -1.0 }),
        })
    }
    fn advance(
        _p: &Valid<PParams<N>>,
        st: &mut PState<N>,
        x: &Signals<N>,
        h: f64,
    ) -> Result<(), LawError> {
        let dq = x.position_error();
        for (s, d) in st.integral.iter_mut().zip(dq) {
            *s += h * d;
        }
        Ok(())
    }
}

impl TableLaw for TestP {
    const ITEM: EnumItem = EnumItem {
        name: "p_test",
        value: 4,
        description: "a P law of the unit tests",
    };
    const ROWS: &'static [Row] = &[gain(
        "Kq",
        1000.0,
        0.0,
        1e9,
        "N/m",
        "",
        "test P gain of joint {i}",
    )
    .axes()];
}

const KQ: fmu_core::Family = fmu_core::table::family(crate::model::ROWS, 3, "Kq");

impl<const N: usize> ModelLaw<N> for TestP {
    const STATE_LEN: usize = N;
    fn params(v: &Store) -> Result<PParams<N>, LawError> {
        Ok(PParams {
            kq: v.reals_at(fmu_core::table::family(crate::model::ROWS, N, "Kq").first),
            tau_max: v.real(Vr::<N>::TAU_MAX),
        })
    }
    fn save(st: &PState<N>, out: &mut Vec<f64>) {
        out.extend_from_slice(&st.integral);
    }
    fn restore(st: &mut PState<N>, d: &[f64]) {
        st.integral.copy_from_slice(d);
    }
}

thread_local! {
    /// Calls of `TestP::validate` on this thread.
    static VALIDATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

#[derive(Default)]
struct Quiet(std::cell::RefCell<Vec<String>>);
impl Log for Quiet {
    fn events_enabled(&self) -> bool {
        false
    }
    fn event(&self, _: &str) {}
    fn warning(&self, m: &str) {
        self.0.borrow_mut().push(m.to_owned());
    }
}

type C = SyncControllerN<3>;
type R = Vr<3>;

#[test]
fn a_fourth_law_is_one_entry() {
    // The selector and the table know it.
    let info = C::info();
    assert_eq!(
        ALLOWED,
        [
            (1, "synchronous"),
            (2, "pid"),
            (3, "adaptive"),
            (4, "p_test")
        ]
    );
    let law = info.variables.iter().find(|v| v.name == "law").unwrap();
    assert_eq!((law.min, law.max), (Some(1.0), Some(4.0)));
    // Its rows come after every other row: no value reference of the other laws moved.
    assert_eq!(KQ.first, R::V_SMOOTH + 1);
    assert_eq!(R::COUNT, KQ.first + 3);
    let names: Vec<&str> = info.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(&names[names.len() - 3..], ["Kq_1", "Kq_2", "Kq_3"]);

    // Through the model: selected by its value, tau from its law, its state saved last.
    let mut values = Store::from_start_values(&info.variables);
    values.set_int(R::LAW, 4);
    values.set_reals_at(KQ.first, &[100.0, 200.0, 300.0]);
    values.set_reals_at(R::Q_REF.first, &[0.05, 0.06, 0.07]);
    values.set_reals_at(R::Q.first, &[0.04, 0.065, 0.07]);
    let log = Quiet::default();
    let mut c = C::new(&values);
    let v0 = VALIDATIONS.with(|c| c.get());
    c.initialize(&mut Context::new(&mut values, 0.0, true, &log))
        .unwrap();
    for k in 0..10 {
        let mut ctx = Context::new(&mut values, k as f64 * 1e-3, false, &log);
        c.calculate(&mut ctx).unwrap();
        c.do_step(&mut ctx, 1e-3).unwrap();
    }
    let tau: [f64; 3] = values.reals_at(R::TAU.first);
    let want = [100.0 * (0.05 - 0.04), 200.0 * (0.06 - 0.065), 0.0];
    assert_eq!(tau, want);
    // Its diagnostics fail (it reports none), its tau stands; the log says so once.
    assert_eq!(log.0.borrow().len(), 1, "{:?}", log.0.borrow());
    // Validated once, though read at every call.
    assert_eq!(VALIDATIONS.with(|c| c.get()) - v0, 1);
    values.set_real(KQ.at(2), 301.0);
    c.calculate(&mut Context::new(&mut values, 0.01, false, &log))
        .unwrap();
    assert_eq!(VALIDATIONS.with(|c| c.get()) - v0, 2);
    // An invalid gain is refused with the law's message.
    values.set_real(KQ.at(1), -1.0);
    let e = c
        .calculate(&mut Context::new(&mut values, 0.01, false, &log))
        .unwrap_err();
    assert!(e.message.contains("Kq of joint 2"), "{}", e.message);
    values.set_real(KQ.at(1), 200.0);

    let mut saved = Vec::new();
    c.save(&mut saved);
    assert_eq!(saved.len(), 3 + 3 + 9 + 3);
    let integral = [0.01 * 1e-2, -0.005 * 1e-2, 0.0];
    for (got, want) in saved[15..].iter().zip(integral) {
        assert!((got - want).abs() < 1e-15, "{saved:?}");
    }
    let at = Restored {
        state: State::StepComplete,
        time: 0.01,
    };
    let mut d = C::new(&values);
    d.restore(&values, &saved, &at).unwrap();
    let mut again = Vec::new();
    d.save(&mut again);
    assert_eq!(again, saved);
    assert!(d.restore(&values, &saved[..17], &at).is_err());
}

#[test]
fn an_unknown_law_names_every_registered_one() {
    let info = C::info();
    let mut values = Store::from_start_values(&info.variables);
    values.set_int(R::LAW, 5);
    let log = Quiet::default();
    let mut c = C::new(&values);
    let e = c
        .initialize(&mut Context::new(&mut values, 0.0, true, &log))
        .unwrap_err();
    assert!(
        e.message.contains(
            "invalid law selector 5 (allowed: 1 = synchronous, 2 = pid, 3 = adaptive, 4 = p_test)"
        ),
        "{}",
        e.message
    );
}

#[test]
fn the_law_selector_names_every_law() {
    let info = C::info();
    let law = info.variables.iter().find(|v| v.name == "law").unwrap();
    assert_eq!(law.ty, VarType::Integer);
    assert_eq!(law.start, Some(1.0));
    for (value, name) in ALLOWED.iter().filter(|(_, n)| *n != "p_test") {
        assert!(
            law.description.contains(&format!("{value} = {name} ")),
            "the description of law names no '{value} = {name}': {}",
            law.description
        );
    }
    let coupling = info
        .variables
        .iter()
        .find(|v| v.name == "coupling")
        .unwrap();
    assert_eq!(
        (coupling.ty, coupling.min, coupling.max),
        (VarType::Integer, Some(1.0), Some(2.0))
    );
    assert!(info.enum_types.is_empty());
}
