//! Variable table: builder, `check_table` on good and broken tables, units, structured names, GUID.

mod common;

use common::{table, Toy};
use fmi2::variables::is_structured_name;
use fmi2::*;

#[test]
fn builder_assigns_indices_names_and_defaults() {
    let (vars, vr) = table();
    // vr == index: each returned vr points at the variable of that name
    for (vr_i, name) in [
        (vr.k.index(), "k"),
        (vr.label.index(), "label"),
        (vr.u.index(), "u"),
        (vr.x.index(), "x"),
        (vr.x_init.index(), "xInit"),
        (vr.time.index(), "time"),
    ] {
        assert_eq!(vars[vr_i].name, name);
    }
    assert_eq!(vr.time.index(), 0);
    assert_eq!(vr.k.index(), 1);
    assert_eq!(vr.r.map(Real::index), [1, 2, 3].map(|k| vr.y.index() + k));
    assert_eq!(vars[vr.r[0].index()].name, "r[1]");
    assert_eq!(vars[vr.r[2].index()].name, "r[3]");
    let k = &vars[vr.k.index()];
    assert_eq!(
        (k.causality, k.variability, k.start.clone()),
        (Causality::Parameter, Variability::Fixed, Some(Start::Real(1.0)))
    );
    assert_eq!((k.min, k.max), (Some(0.0), Some(1e3)));
    assert_eq!(vars[vr.g.index()].variability, Variability::Tunable);
    assert_eq!(vars[vr.u.index()].variability, Variability::Continuous);
    assert_eq!(vars[vr.n.index()].variability, Variability::Discrete);
    assert_eq!(vars[vr.x.index()].variability, Variability::Continuous);
    assert_eq!(vars[vr.steps.index()].variability, Variability::Discrete);
    assert_eq!(vars[vr.positive.index()].variability, Variability::Discrete);
    assert_eq!(vars[vr.x.index()].start, None);
    assert_eq!(vars[vr.y.index()].feedthrough, vec![vr.u.index()]);
    assert!(vars[vr.x.index()].feedthrough.is_empty());
    assert_eq!(vars[vr.x.index()].effective_initial(), Some(Initial::Calculated));
    assert_eq!(vars[vr.u.index()].effective_initial(), None);
    assert_eq!(vars[vr.k.index()].effective_initial(), Some(Initial::Exact));
}

#[test]
fn toy_table_and_model_pass_the_checks() {
    check_table(&table().0).unwrap();
    check_model::<Toy>().unwrap();
}

fn broken(f: impl FnOnce(&mut Vec<Variable>)) -> String {
    let mut vars = table().0;
    f(&mut vars);
    check_table(&vars).expect_err("table should be rejected")
}

#[test]
fn broken_tables_are_rejected_with_the_variable_named() {
    let vr = common::vr();
    let e = broken(|v| v[vr.x0.index()].name = "k".into());
    assert!(e.contains("\"k\"") && e.contains("duplicate"), "{e}");
    let e = broken(|v| v[vr.x0.index()].name = "1x".into());
    assert!(e.contains("\"1x\"") && e.contains("structured"), "{e}");
    let e = broken(|v| v[vr.k.index()].unit = Some("furlong/fortnight"));
    assert!(e.contains("unknown unit \"furlong/fortnight\"") && e.contains("\"k\""), "{e}");
    let e = broken(|v| v[vr.steps.index()].variability = Variability::Continuous);
    assert!(e.contains("\"steps\"") && e.contains("only Real"), "{e}");
    let e = broken(|v| v[vr.k.index()].variability = Variability::Continuous);
    assert!(e.contains("\"k\"") && e.contains("not allowed"), "{e}");
    let e = broken(|v| v[vr.u.index()].variability = Variability::Fixed);
    assert!(e.contains("\"u\"") && e.contains("not allowed"), "{e}");
    let e = broken(|v| v[vr.x.index()].variability = Variability::Tunable);
    assert!(e.contains("\"x\"") && e.contains("not allowed"), "{e}");
    let e = broken(|v| v[vr.k.index()].variability = Variability::Constant);
    assert!(e.contains("\"k\""), "{e}");
    let e = broken(|v| v[vr.k.index()].initial = Some(Initial::Calculated));
    assert!(e.contains("\"k\"") && e.contains("initial=\"calculated\""), "{e}");
    let e = broken(|v| v[vr.u.index()].initial = Some(Initial::Exact));
    assert!(e.contains("\"u\"") && e.contains("initial"), "{e}");
    let e = broken(|v| v[vr.u.index()].start = None);
    assert!(e.contains("\"u\"") && e.contains("start value is required"), "{e}");
    let e = broken(|v| v[vr.k.index()].start = None);
    assert!(e.contains("\"k\"") && e.contains("required"), "{e}");
    let e = broken(|v| v[vr.x.index()].start = Some(Start::Real(1.0)));
    assert!(e.contains("\"x\"") && e.contains("not allowed"), "{e}");
    let e = broken(|v| v[vr.time.index()].start = Some(Start::Real(0.0)));
    assert!(e.contains("\"time\"") && e.contains("not allowed"), "{e}");
    let e = broken(|v| v[vr.k.index()].start = Some(Start::Integer(1)));
    assert!(e.contains("\"k\"") && e.contains("type"), "{e}");
    let e = broken(|v| v[vr.k.index()].start = Some(Start::Real(f64::NAN)));
    assert!(e.contains("\"k\"") && e.contains("not finite"), "{e}");
    let e = broken(|v| v[vr.k.index()].start = Some(Start::Real(2e3)));
    assert!(e.contains("\"k\"") && e.contains("outside"), "{e}");
    let e = broken(|v| v[vr.k.index()].min = Some(5e3));
    assert!(e.contains("min"), "{e}");
    let e = broken(|v| v[vr.positive.index()].min = Some(0.0));
    assert!(e.contains("\"positive\"") && e.contains("min/max"), "{e}");
    let e = broken(|v| v[vr.steps.index()].unit = Some("m"));
    assert!(e.contains("\"steps\"") && e.contains("unit only"), "{e}");
    let e = broken(|v| v[vr.y.index()].feedthrough = vec![vr.k.index()]);
    assert!(e.contains("\"y\"") && e.contains("not an input"), "{e}");
    let e = broken(|v| v[vr.y.index()].feedthrough = vec![999]);
    assert!(e.contains("999") && e.contains("does not exist"), "{e}");
    let e = broken(|v| v[vr.x0.index()].feedthrough = vec![vr.u.index()]);
    assert!(e.contains("\"x0\"") && e.contains("only meaningful for outputs"), "{e}");
    let e = broken(|v| {
        let t = v[vr.time.index()].clone();
        v.push(Variable { name: "time2".into(), ..t })
    });
    assert!(e.contains("independent"), "{e}");
    assert!(check_table(&[]).is_err());
}

#[test]
fn structured_names() {
    for ok in ["x", "_a1", "r[1]", "a.b[2].c", "m[1,2]", "der(x)", "der(a.b[3],2)", "der(m[1,2])"] {
        assert!(is_structured_name(ok), "{ok}");
    }
    for bad in ["", "1x", "a..b", "a.", "r[]", "r[1", "r[a]", "a b", "der()", "der(x,)", "x-y", "'q'"] {
        assert!(!is_structured_name(bad), "{bad}");
    }
}

#[test]
fn unit_table_covers_the_required_units_with_si_exponents() {
    let req =
        ["m", "m/s", "m/s2", "m2", "rad", "rad/s", "rad/s2", "kg", "kg.m2", "N", "N.m", "N.m.s", "N/m2", "s", "1"];
    for u in req {
        assert!(units::is_known(u), "{u}");
    }
    let n = units::lookup("N").unwrap();
    assert_eq!((n.kg, n.m, n.s, n.rad, n.factor), (1, 1, -2, 0, 1.0));
    let nms = units::lookup("N.m.s").unwrap();
    assert_eq!((nms.kg, nms.m, nms.s), (1, 2, -1));
    let p = units::lookup("N/m2").unwrap();
    assert_eq!((p.kg, p.m, p.s), (1, -1, -2));
    let w = units::lookup("rad/s2").unwrap();
    assert_eq!((w.rad, w.s), (1, -2));
    let one = units::lookup("1").unwrap();
    assert_eq!((one.kg, one.m, one.s, one.rad), (0, 0, 0, 0));
    assert!(!units::is_known("furlong"));
    // names unique
    let mut names: Vec<_> = units::UNITS.iter().map(|(n, _)| *n).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), units::UNITS.len());
}

#[test]
fn guid_is_deterministic_formatted_and_tracks_the_interface() {
    let g = guid::<Toy>();
    assert_eq!(g, guid::<Toy>());
    assert_eq!(g.len(), 38);
    let b = g.as_bytes();
    assert_eq!((b[0], b[37]), (b'{', b'}'));
    for (i, c) in g[1..37].char_indices() {
        if [8, 13, 18, 23].contains(&i) {
            assert_eq!(c, '-', "{g}");
        } else {
            assert!(c.is_ascii_hexdigit() && !c.is_ascii_uppercase(), "{g}");
        }
    }
    assert_eq!(&g[15..16], "8", "version nibble: {g}");
    let (vars, vr) = table();
    let base = fmi2::guid::guid_of(Toy::MODEL_IDENTIFIER, Toy::MODEL_NAME, Toy::DEFAULT_EXPERIMENT, &vars);
    assert_eq!(base, g);
    let changed = |f: &dyn Fn(&mut Vec<Variable>)| {
        let mut v = vars.clone();
        f(&mut v);
        fmi2::guid::guid_of(Toy::MODEL_IDENTIFIER, Toy::MODEL_NAME, Toy::DEFAULT_EXPERIMENT, &v)
    };
    assert_ne!(changed(&|v| v[vr.k.index()].name = "kk".into()), base);
    assert_ne!(changed(&|v| v[vr.k.index()].start = Some(Start::Real(2.0))), base);
    assert_ne!(changed(&|v| v[vr.k.index()].unit = Some("rad/s")), base);
    assert_ne!(changed(&|v| v[vr.y.index()].feedthrough.clear()), base);
    assert_ne!(changed(&|v| v.swap(vr.x.index(), vr.y.index())), base);
    assert_ne!(
        changed(&|v| {
            v.pop();
        }),
        base
    );
    assert_ne!(fmi2::guid::guid_of("Other", Toy::MODEL_NAME, Toy::DEFAULT_EXPERIMENT, &vars), base);
}

#[test]
fn values_start_from_the_table_and_typed_accessors_work() {
    let vr = common::vr();
    let mut v = Values::start::<Toy>();
    assert_eq!(v.len(), table().0.len());
    assert_eq!(v.real(vr.k), 1.0);
    assert_eq!(v.integer(vr.n), 1);
    assert!(v.boolean(vr.enabled));
    assert_eq!(v.string(vr.label), "toy & \"friends\"");
    assert_eq!(v.real(vr.x), 0.0);
    v.set_reals(&vr.r, [1.0, 2.0, 3.0]);
    assert_eq!(v.reals(&vr.r), [1.0, 2.0, 3.0]);
    v.set_string(vr.label, "abc");
    assert_eq!(v.string(vr.label), "abc");
    // Handles of another table: an Integer where Toy has the Real k, and a vr Toy does not have.
    let mut other = TableBuilder::new();
    other.time();
    let not_k = other.param_integer("k", 1, "");
    let beyond = other.param_reals::<32>("p", [0.0; 32], None, "")[31];
    assert!(std::panic::catch_unwind(|| Values::start::<Toy>().integer(not_k)).is_err());
    assert!(std::panic::catch_unwind(|| Values::start::<Toy>().real(beyond)).is_err());
}

#[test]
fn detached_context_keeps_messages() {
    let mut ctx = Context::new(Some(std::path::Path::new("/tmp")));
    ctx.log_info("a");
    ctx.log_warning("b");
    assert_eq!(ctx.resources(), Some(std::path::Path::new("/tmp")));
    assert_eq!(ctx.messages(), &[(LogKind::Info, "a".to_string()), (LogKind::Warning, "b".to_string())]);
    assert!(ctx.warned());
}

#[test]
fn model_checks_reject_bad_constants() {
    assert!(is_c_identifier("CislunarDynamics") && is_c_identifier("_a9"));
    assert!(!is_c_identifier("9a") && !is_c_identifier("a-b") && !is_c_identifier(""));
}
