//! The logger's categories and their switches.

use crate::model::TEST_INFO;
use fmi_export::logging::{LOG_CALLS, LOG_ERROR, LOG_EVENTS, Logger};

#[test]
fn debug_logging_categories() {
    let mut l = Logger::new(None, false, TEST_INFO.log_categories);
    assert!(l.is_enabled(LOG_ERROR));
    assert!(!l.is_enabled(LOG_EVENTS));
    l.set_debug_logging(true, &[LOG_EVENTS]).unwrap();
    assert!(l.is_enabled(LOG_EVENTS) && !l.is_enabled(LOG_CALLS));
    assert_eq!(
        l.set_debug_logging(true, &[LOG_CALLS, "nope"]),
        Err("nope".into())
    );
    assert!(!l.is_enabled(LOG_CALLS), "no change on unknown category");
    l.set_debug_logging(false, &[]).unwrap();
    assert!(!l.is_enabled(LOG_ERROR));
}
