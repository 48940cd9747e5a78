//! `fmuResourceLocation` URIs to paths.

use fmi_export::uri::resource_path;
use std::path::PathBuf;

fn p(s: &str) -> PathBuf {
    resource_path(s).unwrap()
}

/// RFC 8089 appendix B/E forms, plus the lenient ones masters emit.
#[test]
fn all_forms() {
    assert_eq!(
        p("file:///tmp/fmu/resources"),
        PathBuf::from("/tmp/fmu/resources")
    );
    assert_eq!(
        p("file:/tmp/fmu/resources"),
        PathBuf::from("/tmp/fmu/resources")
    );
    assert_eq!(p("file:////tmp/fmu"), PathBuf::from("/tmp/fmu"));
    assert_eq!(p("file://localhost/tmp/fmu"), PathBuf::from("/tmp/fmu"));
    assert_eq!(p("FILE://LOCALHOST/tmp/fmu"), PathBuf::from("/tmp/fmu"));
    assert_eq!(
        p("file:///tmp/a%20b/r%C3%A9s/"),
        PathBuf::from("/tmp/a b/rés/")
    );
    assert_eq!(p("file:///tmp/x?query#frag"), PathBuf::from("/tmp/x"));
    assert_eq!(p("/plain/abs"), PathBuf::from("/plain/abs"));
    assert_eq!(p("file://localhost"), PathBuf::from("/"));
}

#[cfg(windows)]
#[test]
fn windows_drives() {
    assert_eq!(
        p("file:///C:/fmu/resources"),
        PathBuf::from("C:/fmu/resources")
    );
    assert_eq!(p("file:/C:/fmu"), PathBuf::from("C:/fmu"));
    assert_eq!(p("file:///c%3A/a%20b"), PathBuf::from("c:/a b"));
    assert_eq!(p("file://C:/fmu"), PathBuf::from("C:/fmu"));
    assert_eq!(p("C:\\fmu\\resources"), PathBuf::from("C:\\fmu\\resources"));
    assert!(resource_path("file://server/share").is_err());
}

#[test]
fn refused_forms() {
    assert!(resource_path("").is_err());
    assert!(resource_path("http://example.com/x").is_err());
    assert!(resource_path("file://otherhost/x").is_err());
    assert!(resource_path("file:relative/x").is_err());
    assert!(resource_path("file:///bad%zzescape").is_err());
    assert!(resource_path("file:///bad%2").is_err());
    assert!(resource_path("file:///bad%FF").is_err());
    assert!(resource_path("relative/path").is_err());
}
