//! Resource-location URI forms (docs/fmi.md §Resources).

use std::path::PathBuf;

use fmi2::uri::resource_path;

fn p(s: &str) -> Option<PathBuf> {
    Some(PathBuf::from(s))
}

#[test]
fn triple_slash_as_fmpy_and_rust_fmi_pass_it() {
    assert_eq!(resource_path("file:///tmp/fmu/resources"), p("/tmp/fmu/resources"));
}

#[test]
fn trailing_slash_as_fmusim_passes_it() {
    assert_eq!(resource_path("file:///tmp/fmu/resources/"), p("/tmp/fmu/resources"));
    assert_eq!(resource_path("file:///tmp/fmu/resources//"), p("/tmp/fmu/resources"));
    assert_eq!(resource_path("file:///"), p("/"));
}

#[test]
fn single_slash_form() {
    assert_eq!(resource_path("file:/tmp/fmu/resources"), p("/tmp/fmu/resources"));
}

#[test]
fn localhost_authority() {
    assert_eq!(resource_path("file://localhost/tmp/fmu/resources"), p("/tmp/fmu/resources"));
    assert_eq!(resource_path("FILE://LOCALHOST/tmp/x/"), p("/tmp/x"));
}

#[test]
fn percent_decoding() {
    assert_eq!(resource_path("file:///tmp/my%20fmu/res%2Fources"), p("/tmp/my fmu/res/ources"));
    assert_eq!(resource_path("file:///tmp/%C3%A9t%C3%A9"), p("/tmp/été"));
    assert_eq!(resource_path("file:///tmp/100%"), p("/tmp/100%")); // malformed escape kept literally
    assert_eq!(resource_path("file:///tmp/a%zzb"), p("/tmp/a%zzb"));
}

#[test]
fn query_and_fragment_are_dropped() {
    assert_eq!(resource_path("file:///tmp/r?x=1"), p("/tmp/r"));
    assert_eq!(resource_path("file:///tmp/r#frag"), p("/tmp/r"));
}

#[test]
fn bare_absolute_path_is_accepted() {
    assert_eq!(resource_path("/tmp/fmu/resources/"), p("/tmp/fmu/resources"));
}

#[test]
fn unusable_forms_give_none() {
    for bad in [
        "",
        "   ",
        "http://example.invalid/r",
        "file://otherhost/tmp/r",
        "file:relative/dir",
        "relative/dir",
        "file://",
        "file:",
    ] {
        assert_eq!(resource_path(bad), None, "{bad:?}");
    }
}

#[test]
fn null_uri_gives_no_resources_but_instantiates() {
    // NULL is handled in fmi2Instantiate: the model gets `None`; see lifecycle.rs `instantiate_without_resources`.
    assert_eq!(resource_path(""), None);
}

#[test]
fn a_multibyte_character_across_the_scheme_boundary_gives_none_not_a_panic() {
    // Found by the FMI fuzzer (tests/fuzz): the fifth byte of "ab€…" is inside '€', and slicing `[..5]` panicked,
    // so fmi2Instantiate returned NULL with "internal panic" for a valid GUID.
    for bad in ["ab\u{20ac}xyz", "file\u{e9}/tmp", "\u{1f600}\u{1f600}"] {
        assert_eq!(resource_path(bad), None, "{bad:?}");
    }
    assert_eq!(resource_path("FILE:/tmp/\u{e9}"), Some(std::path::PathBuf::from("/tmp/\u{e9}")));
}
