//! `harness guidance nlp` from the default scenario: every phase converges and is feasible on a fresh shot, and
//! its ΔV lies within 20 % of the paper's Tables 1–2 (issue 5 acceptance 3 for the close-range phase, from the
//! mission-design HP1 and HP2).

use harness::guidance_nlp::{run, NlpArgs, NlpPhase};

#[test]
fn every_phase_converges_next_to_the_paper_tables() {
    let runs = tempfile::tempdir().unwrap();
    for (phase, paper) in [(NlpPhase::CloseRange, 8.74), (NlpPhase::Closing, 0.81), (NlpPhase::Final, 0.16)] {
        let s = run(
            &NlpArgs { phase, poly_degree: 2, fourier_order: 4, tilt_deg: 1.0 },
            runs.path(),
            &format!("{phase:?}"),
        )
        .unwrap();
        eprintln!(
            "{phase:?}: ΔV {:.4} m/s (paper {paper}), {} iterations, {} propagations",
            s.dv_mps, s.iterations, s.propagations
        );
        assert!(s.converged && s.feasible, "{s:?}");
        assert!((s.dv_mps / paper - 1.0).abs() < 0.2, "{phase:?}: ΔV {} vs paper {paper}", s.dv_mps);
        assert!(s.defects.pos < 1e-2 && s.defects.vel < 1e-5, "{s:?}");
        assert!(runs.path().join(format!("{phase:?}/problem.json")).is_file());
    }
}
