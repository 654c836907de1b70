//! The generated readme interface table: one row per variable, arrays folded, spliced between the markers.

mod common;

use common::Toy;
use fmi2::interface::{splice, table_markdown, MarkerError, BEGIN, END};
use fmi2::TableBuilder;

#[test]
fn toy_table_has_one_row_per_variable_and_folds_the_array() {
    let t = fmi2::interface_table::<Toy>();
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(lines[0], "| Variable | Causality | Type | Start | Unit | Description |");
    // 19 variables, r[1..3] folded into one row
    assert_eq!(lines.len(), 2 + 19 - 2, "{t}");
    assert!(t.contains("| `r[1..3]` | output | Real |  | m | (x, 2x, 3x) |"), "{t}");
    assert!(t.contains("| `k` | parameter | Real | 1.0 | 1/s | Decay rate (> 0) |"), "{t}");
    assert!(t.contains("| `g` | parameter (tunable) | Real | 0.5 | 1 | Feedthrough gain <y = x + g*u> |"), "{t}");
    assert!(t.contains("| `label` | parameter | String | \"toy & \"friends\"\" |  | A string parameter |"), "{t}");
    assert!(t.contains("| `enabled` | parameter | Boolean | true |  | Integrate x |"), "{t}");
}

#[test]
fn arrays_fold_only_when_complete_and_list_distinct_starts() {
    let mut b = TableBuilder::new();
    b.param_reals("a", [1.0, 2.0, 3.0], Some("m"), "vector | with a pipe");
    b.param_reals("same", [0.5; 2], None, "");
    b.param_reals("q", [0.0, 0.0, 0.0, 1.0], None, "");
    for i in 1..=2 {
        for k in 1..=3 {
            b.output_real(&format!("m[{i}].p[{k}]"), None, "matrix");
        }
        b.output_boolean(&format!("m[{i}].ok"), "flag");
    }
    b.output_real("gap[1]", None, "");
    b.output_real("gap[3]", None, "");
    let t = table_markdown(&b.finish());
    assert!(t.contains("| `a[1..3]` | parameter | Real | 1.0, 2.0, 3.0 | m | vector \\| with a pipe |"), "{t}");
    assert!(t.contains("| `same[1..2]` | parameter | Real | 0.5 |  |  |"), "{t}");
    assert!(t.contains("| `q[1..4]` | parameter | Real | 0.0, 0.0, 0.0, 1.0 |  |  |"), "{t}");
    assert!(t.contains("| `m[1..2].p[1..3]` | output | Real |"), "{t}");
    assert!(t.contains("| `m[1..2].ok` | output | Boolean |"), "{t}");
    assert!(t.contains("| `gap[1]` |") && t.contains("| `gap[3]` |"), "incomplete arrays are not folded: {t}");
}

#[test]
fn splice_replaces_only_the_text_between_the_markers() {
    let readme = format!("# T\n\nintro\n{BEGIN}\nold table\n{END}\n\nrest\n");
    let s = splice(&readme, "| new |\n").unwrap();
    assert_eq!(s, format!("# T\n\nintro\n{BEGIN}\n| new |\n{END}\n\nrest\n"));
    assert_eq!(splice(&s, "| new |\n").unwrap(), s, "idempotent");
    assert_eq!(splice("no markers", ""), Err(MarkerError::MissingBegin));
    assert_eq!(splice(&format!("{END}\n{BEGIN}\n"), ""), Err(MarkerError::MissingEnd));
}
