//! What the program is doing, for the message of a panic: every command says which file it is
//! working on, so that a panic (a bug) names the input that caused it.

use std::cell::RefCell;

thread_local! {
    static DOING: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// While alive, `what` ("loading the hand hands/x.xml") is part of this thread's activity.
pub struct Doing(());

impl Drop for Doing {
    fn drop(&mut self) {
        DOING.with(|d| d.borrow_mut().pop());
    }
}

/// Records `what` the thread is doing until the returned guard is dropped.
pub fn doing(what: impl Into<String>) -> Doing {
    DOING.with(|d| d.borrow_mut().push(what.into()));
    Doing(())
}

/// The thread's activity, outermost first ("scoring g.json: loading the hand h.xml"); empty
/// when nothing is recorded. Never panics (it runs inside the panic hook).
pub fn current() -> String {
    DOING
        .try_with(|d| d.try_borrow().map(|d| d.join(": ")).unwrap_or_default())
        .unwrap_or_default()
}
