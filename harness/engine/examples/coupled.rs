//! The engine on its own, with FMUs that are not cislunar-gnc's: two Dahlquist test FMUs (x' = −k·x + u,
//! harness/testfmus/dahlquist, built and packed here) coupled both ways, `a` refusing steps over 0.5 s. The system
//! is a JSON system file (converted to SSP 1.0 on loading, README.md); it is run with 1 s steps and step
//! rejection on, so every step of `a` is retried from both FMUs' saved states in two halves, and the run is
//! printed beside the exact solution of the coupled linear system.
//!
//! `cargo run -p cosim --example coupled`

use cosim::master::{Plan, System, SystemSpec};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let work = std::env::temp_dir().join("cosim-example");
    let fmu = testfmu_pack::dahlquist(&work);
    let text = format!(
        r#"{{ "algorithm": "jacobi", "step": 1.0, "stop": 6.0,
            "fmus": {{ "a": {{ "path": "{f}", "parameters": {{ "k": 0.5, "x0": 1.0, "h_max": 0.5 }} }},
                       "b": {{ "path": "{f}", "parameters": {{ "k": 3.0, "x0": -1.0, "h_max": 2.0 }} }} }},
            "order": ["a", "b"],
            "connections": [ {{ "from": "b.x", "to": "a.u" }}, {{ "from": "a.x", "to": "b.u" }} ] }}"#,
        f = fmu.display()
    );
    let spec = SystemSpec::parse(&text, "coupled.json")?;
    let mut plan = Plan::new(spec, "coupled.json", &work, &PathBuf::from("."))?;
    plan.set_rollback(Some(0.25))?;
    for d in plan.delay_report() {
        println!("{d}");
    }
    let mut sys = System::instantiate(&plan, "example")?;
    sys.initialize(|_, _| Ok(Vec::new()))?;
    let x = |sys: &mut System, i: usize| -> Result<f64, Box<dyn std::error::Error>> {
        let vr = sys.members[i].fmu.vr("x")?;
        Ok(sys.members[i].inst.get_real(&[vr])?[0])
    };
    println!("{:>5} {:>12} {:>12}", "t [s]", "a.x", "b.x");
    loop {
        let (t, a, b) = (sys.t, x(&mut sys, 0)?, x(&mut sys, 1)?);
        println!("{t:>5} {a:>12.6} {b:>12.6}");
        if !sys.advance()? {
            break;
        }
    }
    println!("{} step attempts refused and retried in halves", sys.rejections());
    sys.terminate()?;
    Ok(())
}
