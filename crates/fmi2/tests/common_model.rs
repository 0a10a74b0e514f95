// A small test model for the layer: y = k * u + x, x' = u (Euler over the step).
// `u = 13` makes `calculate` panic (to test panic containment); `u = -1` makes do_step discard.
use fmi2::*;

#[derive(Clone, Debug, Default)]
pub struct Gain {
    pub x: f64,
}

pub const U: u32 = 0;
pub const K: u32 = 1;
pub const Y: u32 = 2;
pub const MODE: u32 = 3;
pub const FLAG: u32 = 4;
pub const N: u32 = 5;

impl Model for Gain {
    const MODEL_IDENTIFIER: &'static str = "Gain";
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Gain",
            description: "test model: y = k u + x, x' = u; 100% sure",
            author: "test",
            version: "0.1",
            license: Some(env!("CARGO_PKG_LICENSE")),
            copyright: None,
            capabilities: fmi2::Capabilities::ALL,
            start_time: 0.0,
            stop_time: Some(1.0),
            step_size: 0.01,
            variables: vec![
                Variable::real("u", U)
                    .input(0.0)
                    .unit("m")
                    .describe("input"),
                Variable::real("k", K).tunable(2.0).describe("gain"),
                Variable::real("y", Y)
                    .output()
                    .unit("m")
                    .display_unit("mm")
                    .depends_on([U])
                    .initial_depends_on([U, K]),
                Variable::enumeration("mode", MODE, "Mode").fixed(1.0),
                Variable::boolean("flag", FLAG).tunable(0.0),
                Variable::integer("n", N).fixed(3.0).min(0.0).max(10.0),
            ],
            enum_types: vec![EnumType {
                name: "Mode",
                description: "a mode",
                items: vec![
                    EnumItem {
                        name: "a",
                        value: 1,
                        description: "first",
                    },
                    EnumItem {
                        name: "b",
                        value: 2,
                        description: "second",
                    },
                ],
            }],
        }
    }
    fn new(_v: &Store) -> Self {
        Gain::default()
    }
    fn initialize(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        self.x = 0.0;
        Ok(())
    }
    fn calculate(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        let u = ctx.values.real(U);
        if u == 13.0 {
            panic!("forced panic for the test, 100% intended");
        }
        let y = ctx.values.real(K) * u + self.x;
        ctx.values.set_real(Y, y);
        Ok(())
    }
    fn do_step(&mut self, ctx: &mut Context, h: f64) -> Result<(), ModelError> {
        let u = ctx.values.real(U);
        if u == -1.0 {
            return Err(ModelError::discard(format!("u = -1 at t = {}", ctx.time)));
        }
        if u == -2.0 {
            return Err(ModelError::end_simulation(format!(
                "u = -2 at t = {}: the end",
                ctx.time
            )));
        }
        self.x += h * u;
        Ok(())
    }
    fn save(&self, out: &mut Vec<f64>) {
        out.push(self.x);
    }
    fn restore(&mut self, _v: &Store, d: &[f64], _at: &Restored) -> Result<(), String> {
        let [x] = d else {
            return Err(format!("{} numbers, expected 1", d.len()));
        };
        if !x.is_finite() {
            return Err(format!("x = {x} is not finite"));
        }
        self.x = *x;
        Ok(())
    }
}
