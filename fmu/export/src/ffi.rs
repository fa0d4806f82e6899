//! Pointer checks and the panic guard shared by the FMI 3.0 and 2.0 entry points.
//! This module and `ffi3`/`ffi2` hold all of the workspace's `unsafe` code.

use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::instance::{Instance, Snapshot, panic_message};
use crate::log::Status;
use crate::model::FmuModel;

/// A slice from a C pointer and a length: empty for `n == 0` (the pointer may then
/// be null), an error for a null or misaligned pointer with `n > 0`.
///
/// # Safety
/// For `n > 0` and a non-null aligned `p`, `p` must point to `n` readable `T`s that
/// stay valid and unaliased by writes for `'a`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("`{what}` is a null pointer but its length is {n}"));
    }
    if !p.is_aligned() {
        return Err(format!("`{what}` is not aligned"));
    }
    // SAFETY: non-null, aligned, and the caller promises n readable elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Like [`slice`], mutable.
///
/// # Safety
/// As [`slice`], and the memory must be writable and not otherwise referenced.
pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("`{what}` is a null pointer but its length is {n}"));
    }
    if !p.is_aligned() {
        return Err(format!("`{what}` is not aligned"));
    }
    // SAFETY: as above.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// Writes `v` through an output pointer, an error if it is null or misaligned.
///
/// # Safety
/// A non-null aligned `p` must be writable.
pub(crate) unsafe fn write_out<T>(p: *mut T, v: T, what: &str) -> Result<(), String> {
    if p.is_null() || !p.is_aligned() {
        return Err(format!("output pointer `{what}` is null or misaligned"));
    }
    // SAFETY: checked non-null and aligned; the caller promises it is writable.
    unsafe { p.write(v) };
    Ok(())
}

/// A UTF-8 string from a C string; `None` for null.
///
/// # Safety
/// A non-null `p` must point to a NUL-terminated string.
pub(crate) unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: non-null and NUL-terminated per the caller.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str().map(Some).map_err(|_| format!("`{what}` is not valid UTF-8"))
}

/// The instance behind an FMI instance pointer, or `None` for null, misaligned or
/// freed/foreign pointers (magic check; a best effort for non-null garbage).
///
/// # Safety
/// A non-null aligned `p` must come from this crate's instantiate functions for the
/// same `M` and not have been freed.
pub(crate) unsafe fn instance<'a, M: FmuModel>(p: *mut c_void) -> Option<&'a mut Instance<M>> {
    let p = p.cast::<Instance<M>>();
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: per the caller, p points to a live Instance<M>.
    let i = unsafe { &mut *p };
    i.is_valid().then_some(i)
}

/// Runs `f` on the instance behind `p` under `catch_unwind`: a returned `Err` or a
/// caught panic is logged through the instance's callback, puts the instance into
/// the Error state, and gives `Status::Error`. A null or invalid instance pointer
/// gives `Status::Error` without anything to log through.
///
/// # Safety
/// As [`instance`].
pub(crate) unsafe fn run<M: FmuModel>(
    p: *mut c_void,
    fname: &str,
    f: impl FnOnce(&mut Instance<M>) -> Result<Status, String>,
) -> Status {
    let outer = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: per the caller.
        let Some(inst) = (unsafe { instance::<M>(p) }) else {
            return Status::Error;
        };
        match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
            Ok(Ok(s)) => s,
            Ok(Err(msg)) => inst.fail(fname, &msg),
            Err(payload) => {
                let msg = format!("panic: {}", panic_message(&*payload));
                inst.fail(fname, &msg)
            }
        }
    }));
    outer.unwrap_or(Status::Error)
}

/// Frees an instance (null is ignored), catching a panic in the model's `Drop`.
///
/// # Safety
/// As [`instance`]; `p` must not be used afterwards.
pub(crate) unsafe fn free<M: FmuModel>(p: *mut c_void) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: per the caller.
        if let Some(inst) = unsafe { instance::<M>(p) } {
            inst.invalidate();
            // SAFETY: created by Box::into_raw in the instantiate functions.
            drop(unsafe { Box::from_raw(std::ptr::from_mut(inst)) });
        }
    }));
}

/// Boxes an instance into an FMI instance pointer.
pub(crate) fn into_raw<M: FmuModel>(i: Instance<M>) -> *mut c_void {
    Box::into_raw(Box::new(i)).cast()
}

/// Stores a snapshot through an FMU state output pointer: in place of `*out` if it
/// is not null (it must then be a live state of this instance), otherwise as a new
/// state. The instance owns every state it hands out (see [`Instance::store_fmu_state`]).
///
/// # Safety
/// `out` must be null or point to a readable and writable pointer.
pub(crate) unsafe fn store_snapshot<M: FmuModel>(
    inst: &mut Instance<M>,
    out: *mut *mut c_void,
    s: Snapshot<M>,
) -> Result<(), String> {
    if out.is_null() || !out.is_aligned() {
        return Err("FMU state output pointer is null or misaligned".to_owned());
    }
    // SAFETY: checked non-null and aligned; readable per the caller.
    let cur = unsafe { *out };
    let p = inst.store_fmu_state(cur, s)?;
    // SAFETY: as above, writable per the caller.
    unsafe { *out = p };
    Ok(())
}

/// Frees the FMU state `*p` of this instance and sets `*p` to null (null `p` or
/// `*p == null` is ignored).
///
/// # Safety
/// `p` must be null or point to a readable and writable pointer.
pub(crate) unsafe fn free_snapshot<M: FmuModel>(
    inst: &mut Instance<M>,
    p: *mut *mut c_void,
) -> Result<(), String> {
    if p.is_null() {
        return Ok(());
    }
    if !p.is_aligned() {
        return Err("FMU state pointer is misaligned".to_owned());
    }
    // SAFETY: checked non-null and aligned.
    let cur = unsafe { *p };
    if cur.is_null() {
        return Ok(());
    }
    inst.free_fmu_state(cur)?;
    // SAFETY: checked above.
    unsafe { *p = std::ptr::null_mut() };
    Ok(())
}

/// Decodes an FMI 2.0 `fmuResourceLocation` URI (`file:///abs/path`,
/// `file://localhost/abs/path`, `file:/abs/path`, percent-encoded) to a path.
#[must_use]
pub fn decode_file_uri(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let slash = r.find('/')?;
        let (auth, p) = r.split_at(slash);
        if !(auth.is_empty() || auth.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        p
    } else {
        rest
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else if bytes[i] == b'%' {
            return None;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    if cfg!(windows) {
        drop_slash_before_drive(&mut out);
    }
    path_from_bytes(&out)
}

/// `file:///C:/dir` names the Windows path `C:/dir`, not `/C:/dir`: the URI path's leading
/// slash before a drive letter is removed.
pub(crate) fn drop_slash_before_drive(path: &mut Vec<u8>) {
    if path.len() >= 3 && path[0] == b'/' && path[1].is_ascii_alphabetic() && path[2] == b':' {
        path.remove(0);
    }
}

/// A path from the bytes of a C string the master passed: the bytes themselves on Unix
/// (paths are byte strings there); UTF-8 elsewhere (`None` when they are not).
#[must_use]
pub fn path_from_bytes(bytes: &[u8]) -> Option<std::path::PathBuf> {
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        Some(std::path::PathBuf::from(std::ffi::OsStr::from_bytes(bytes)))
    }
    #[cfg(not(unix))]
    {
        std::str::from_utf8(bytes).ok().map(std::path::PathBuf::from)
    }
}
