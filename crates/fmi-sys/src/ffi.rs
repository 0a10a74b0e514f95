//! Reading C arguments and reporting panics at the FMI boundary, for both exporters and the
//! importer. Every function that dereferences a pointer is `unsafe` with its contract in
//! `# Safety`; a NULL pointer is `None`, never dereferenced.
#![allow(unsafe_code)] // the FMI boundary: every unsafe block has a `// SAFETY:` comment

use std::ffi::{CStr, c_char};

/// The message of a caught panic payload (`&str` or `String`), or `"(no message)"`.
pub fn panic_text(p: &(dyn std::any::Any + Send)) -> &str {
    p.downcast_ref::<&str>()
        .copied()
        .or_else(|| p.downcast_ref::<String>().map(|s| s.as_str()))
        .unwrap_or("(no message)")
}

/// Borrow a C array as a slice (empty when n == 0, whatever the pointer); `None` if the
/// pointer is NULL.
///
/// # Safety
/// `p` must point to `n` valid elements when non-null, for `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and, by the caller's contract, valid for n elements.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Borrow a writable C array as a slice (empty when n == 0); `None` if the pointer is NULL.
///
/// # Safety
/// `p` must point to `n` writable elements when non-null, not aliased for `'a`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and, by the caller's contract, valid and exclusive for n elements.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string argument as `&str`; `None` if NULL or not UTF-8.
///
/// # Safety
/// `s` must be NULL or a NUL-terminated string valid for `'a`.
pub unsafe fn str_arg<'a>(s: *const c_char) -> Option<&'a str> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-null, NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(s) }.to_str().ok()
}

/// A C string as an owned `String` (invalid UTF-8 replaced); `None` if NULL.
///
/// # Safety
/// `s` must be NULL or a NUL-terminated string valid for the call.
pub unsafe fn string_lossy(s: *const c_char) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-null, NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}
