//! FMU state: get/set/free, serialize/deserialize (bit-identical continuation), corruption handling.

mod common;

use common::*;
use fmi2::ffi::*;
use fmi2::{Mode, Snapshot, Values};

/// Values of every Real/Integer/Boolean output after the step, as bits.
fn outputs(f: &Fmu) -> Vec<u64> {
    let v = vr();
    let (s, r) = f.get_reals(&[v.x, v.y, v.r[0], v.r[1], v.r[2], v.time]);
    assert_eq!(s, OK);
    let mut out: Vec<u64> = r.iter().map(|x| x.to_bits()).collect();
    out.push(f.get_int(v.steps).1 as u64);
    out.push(f.get_int(v.label_len).1 as u64);
    out.push(f.get_bool(v.positive).1 as u64);
    out
}

fn run(f: &Fmu, from: usize, to: usize) {
    let v = vr();
    for n in from..to {
        let tc = n as f64 * 0.1;
        let h = (n + 1) as f64 * 0.1 - tc;
        assert_eq!(f.set_reals(&[v.u], &[(n as f64 * 0.37).sin()]), OK);
        assert_eq!(f.step(tc, h), OK, "{}", f.logs.text());
    }
}

#[test]
fn save_step_restore_step_is_bit_identical() {
    let f = Fmu::new("a");
    f.init(None);
    run(&f, 0, 5);
    let (s, st) = f.get_state();
    assert_eq!(s, OK);
    let at_t1 = outputs(&f);
    run(&f, 5, 10);
    let at_t2 = outputs(&f);
    assert_eq!(f.set_state(st), OK);
    assert_eq!(f.mode(), Mode::StepComplete);
    assert_eq!(outputs(&f), at_t1);
    run(&f, 5, 10);
    assert_eq!(outputs(&f), at_t2);
    let mut st = st;
    assert_eq!(f.free_state(&mut st), OK);
    assert!(st.is_null());
}

#[test]
fn serialize_then_deserialize_into_a_fresh_instance_is_bit_identical() {
    let a = Fmu::new("a");
    a.init(None);
    run(&a, 0, 5);
    let (_, st) = a.get_state();
    let (s, bytes) = a.serialize(st);
    assert_eq!(s, OK);
    assert!(bytes.starts_with(b"CGFMI2ST"));
    run(&a, 5, 10);
    let ref_t2 = outputs(&a);

    // fresh instance, never initialized (fmpy `simulate_fmu(fmu_state=...)` does exactly this)
    let b = Fmu::new("b");
    let (s, st_b) = b.deserialize(&bytes);
    assert_eq!(s, OK, "{}", b.logs.text());
    assert_eq!(b.set_state(st_b), OK);
    assert_eq!(b.mode(), Mode::StepComplete);
    assert!((b.inst().time() - 0.5).abs() < 1e-15);
    // restored() re-attached the non-serialized label cache
    assert_eq!(b.inst().model().label_cache.as_deref(), Some("toy & \"friends\""));
    run(&b, 5, 10);
    assert_eq!(outputs(&b), ref_t2);
    // serialization is deterministic
    let (_, st_b2) = b.get_state();
    let (_, bytes_b) = b.serialize(st_b2);
    let (_, st_a2) = a.get_state();
    assert_eq!(a.serialize(st_a2).1, bytes_b);
    for (f, mut s) in [(&a, st), (&a, st_a2), (&b, st_b), (&b, st_b2)] {
        assert_eq!(f.free_state(&mut s), OK);
    }
}

#[test]
fn corrupted_truncated_or_foreign_bytes_are_rejected_without_panicking() {
    let a = Fmu::new("a");
    a.init(None);
    run(&a, 0, 3);
    let (_, st) = a.get_state();
    let (_, good) = a.serialize(st);
    let b = Fmu::new("b");
    let reject = |bytes: &[u8], what: &str| {
        b.logs.clear();
        let (s, p) = b.deserialize(bytes);
        assert_eq!(s, ERROR, "{what}");
        assert!(p.is_null(), "{what}");
        let log = b.logs.text();
        assert!(log.contains("fmi2DeSerializeFMUstate"), "{what}: {log}");
        log
    };
    assert!(reject(&[], "empty").contains("shorter"));
    assert!(reject(&good[..good.len() - 1], "truncated").contains("size mismatch"));
    let mut long = good.clone();
    long.push(0);
    assert!(reject(&long, "extended").contains("size mismatch"));
    let mut m = good.clone();
    m[0] ^= 1;
    assert!(reject(&m, "magic").contains("magic"));
    let mut m = good.clone();
    m[8] = 9;
    assert!(reject(&m, "version").contains("version"));
    let mut m = good.clone();
    let last = m.len() - 1;
    m[last] ^= 0x40;
    assert!(reject(&m, "payload bit").contains("checksum"));
    // every single-byte corruption is caught
    for i in 0..good.len() {
        let mut m = good.clone();
        m[i] = m[i].wrapping_add(1);
        reject(&m, &format!("byte {i}"));
    }
    // well-formed container, foreign content
    let frame = |payload: Vec<u8>| {
        let mut o = b"CGFMI2ST".to_vec();
        o.extend_from_slice(&1u32.to_le_bytes());
        o.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        o.extend_from_slice(&fmi2::guid::fnv1a64(&payload).to_le_bytes());
        o.extend_from_slice(&payload);
        o
    };
    assert!(reject(&frame(vec![1, 2, 3]), "garbage").contains("undecodable"));
    let snap = a.inst().get_state();
    let other = postcard::to_allocvec(&("{11111111-2222-8333-8444-555555555555}", &snap)).unwrap();
    assert!(reject(&frame(other), "guid").contains("GUID"));
    let (vars, _) = table();
    let wrong = Snapshot { values: Values::from_table(&vars[..4]), ..snap.clone() };
    let p = postcard::to_allocvec(&(fmi2::guid::<Toy>(), &wrong)).unwrap();
    assert!(reject(&frame(p), "values").contains("variable table"));
    let mut trailing = postcard::to_allocvec(&(fmi2::guid::<Toy>(), &snap)).unwrap();
    trailing.push(0);
    assert!(reject(&frame(trailing), "trailing").contains("trailing"));
    // the correctly framed original still works
    let p = postcard::to_allocvec(&(fmi2::guid::<Toy>(), &snap)).unwrap();
    let (s, mut st_b) = b.deserialize(&frame(p));
    assert_eq!(s, OK);
    assert_eq!(b.free_state(&mut st_b), OK);
    let mut st = st;
    assert_eq!(a.free_state(&mut st), OK);
}

#[test]
fn get_state_overwrites_a_given_state_and_bad_pointers_are_errors() {
    let f = Fmu::new("a");
    f.init(None);
    let (_, mut st) = f.get_state();
    let first = st;
    run(&f, 0, 2);
    let t = f.inst().time();
    assert_eq!(unsafe { fmi2::export::get_fmu_state::<Toy>(f.c, &mut st) }, OK);
    assert_eq!(st, first, "overwritten in place");
    run(&f, 2, 4);
    assert_eq!(f.set_state(st), OK);
    assert_eq!(f.inst().time(), t);
    // size / serialize with bad arguments
    let mut n = 0usize;
    unsafe {
        assert_eq!(fmi2::export::serialized_fmu_state_size::<Toy>(f.c, st, std::ptr::null_mut()), ERROR);
        assert_eq!(fmi2::export::serialized_fmu_state_size::<Toy>(f.c, st, &mut n), OK);
        let mut buf = vec![0u8; n - 1];
        assert_eq!(fmi2::export::serialize_fmu_state::<Toy>(f.c, st, buf.as_mut_ptr() as *mut Fmi2Byte, n - 1), ERROR);
        assert!(f.logs.text().contains("too small"));
        assert_eq!(fmi2::export::get_fmu_state::<Toy>(f.c, std::ptr::null_mut()), ERROR);
    }
    assert_eq!(f.set_state(std::ptr::null_mut()), ERROR);
    let mut junk = [0u64; 8];
    assert_eq!(f.set_state(junk.as_mut_ptr() as Fmi2FmuState), ERROR);
    let mut j = junk.as_mut_ptr() as Fmi2FmuState;
    assert_eq!(f.free_state(&mut j), ERROR, "foreign pointer not freed");
    assert_eq!(f.free_state(&mut st), OK);
    assert!(st.is_null());
    assert_eq!(f.free_state(&mut st), OK, "freeing NULL is a no-op");
    assert_eq!(unsafe { fmi2::export::free_fmu_state::<Toy>(f.c, std::ptr::null_mut()) }, OK);
}

#[test]
fn states_restore_their_mode() {
    let f = Fmu::new("a");
    let v = vr();
    assert_eq!(f.set_reals(&[v.k], &[2.0]), OK);
    let (_, mut inst_st) = f.get_state(); // in instantiated
    f.init(None);
    run(&f, 0, 1);
    assert_eq!(f.set_state(inst_st), OK);
    assert_eq!(f.mode(), Mode::Instantiated);
    assert_eq!(f.setup(0.0, None), OK, "back in instantiated: setup is legal again");
    // a state saved in stepFailed restores as stepComplete
    assert_eq!(f.set_reals(&[v.h_max], &[0.05]), OK);
    f.init(None);
    assert_eq!(f.step(0.0, 0.1), DISCARD);
    let (_, mut failed) = f.get_state();
    assert_eq!(f.terminate(), OK);
    assert_eq!(f.set_state(failed), OK);
    assert_eq!(f.mode(), Mode::StepComplete);
    assert_eq!(f.step(0.0, 0.05), OK);
    assert_eq!(f.free_state(&mut inst_st), OK);
    assert_eq!(f.free_state(&mut failed), OK);
}

#[test]
fn a_failing_restore_hook_enters_the_error_state() {
    let f = Fmu::new("a");
    assert_eq!(f.set_int(vr().fail_mode, FAIL_RESTORE_ERROR), OK);
    f.init(None);
    run(&f, 0, 1);
    let (_, mut st) = f.get_state();
    assert_eq!(f.set_state(st), ERROR);
    assert_eq!(f.mode(), Mode::Error);
    assert!(f.logs.text().contains("failMode = 4"));
    assert_eq!(f.free_state(&mut st), OK);
}
