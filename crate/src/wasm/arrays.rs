//! The caller's typed arrays, read into WASM memory safely: each checked
//! before any element is read — a `Float64Array` (not another element
//! type), not detached (a buffer transferred to a worker), its length
//! allowed (in constant time, so a huge array costs nothing and leaves no
//! memory behind) — and copied by a call that catches, so nothing a
//! caller's array does (a shared or resizable buffer changed meanwhile, a
//! subclass's throwing getter) can unwind through WASM frames.

use js_sys::{Float64Array, Function, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use super::{js_error, thrown};
use crate::error::Error;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(catch, js_namespace = ArrayBuffer, js_name = isView)]
    fn is_view(value: &JsValue) -> Result<bool, JsValue>;
}

/// Whether `value` is a typed array or a DataView (a caught check).
pub(super) fn is_typed(value: &JsValue) -> bool {
    is_view(value).unwrap_or(false)
}

/// A caller's Float64Array, checked to be one and readable, its length known.
pub(super) struct Floats<'a> {
    array: &'a Float64Array,
    name: &'a str,
    pub len: usize,
}

fn refused(name: &str, message: impl Into<String>) -> JsError {
    js_error(Error::field(name, message.into()))
}

/// `value` as a [`Floats`], or the error naming `name`.
pub(super) fn floats<'a>(value: &'a JsValue, name: &'a str) -> Result<Floats<'a>, JsError> {
    let array = value
        .dyn_ref::<Float64Array>()
        .ok_or_else(|| refused(name, "must be a Float64Array"))?;
    let get = |on: &JsValue, key: &str| {
        Reflect::get(on, &key.into())
            .map_err(|e| refused(name, format!("cannot be read: {}", thrown(&e))))
    };
    let buffer = get(array, "buffer")?;
    // `detached` where the engine has it; else an empty buffer whose own
    // `slice` refuses it (a detached buffer's does).
    let detached = match get(&buffer, "detached")?.as_bool() {
        Some(d) => d,
        None => {
            get(&buffer, "byteLength")?.as_f64() == Some(0.0)
                && get(&buffer, "slice")?
                    .dyn_into::<Function>()
                    .is_ok_and(|slice| slice.call0(&buffer).is_err())
        }
    };
    if detached {
        return Err(refused(
            name,
            "is detached (its buffer was transferred, to a worker perhaps); allowed: a Float64Array this thread holds",
        ));
    }
    let len = get(array, "length")?
        .as_f64()
        .filter(|n| n.fract() == 0.0 && *n >= 0.0)
        .ok_or_else(|| refused(name, "has no length"))?;
    Ok(Floats {
        array,
        name,
        len: len as usize,
    })
}

impl Floats<'_> {
    /// The values, once the length has been found allowed: `allowed`
    /// says why not (its words follow the name).
    pub fn read(
        self,
        allowed: impl FnOnce(usize) -> Result<(), String>,
    ) -> Result<Vec<f64>, JsError> {
        allowed(self.len).map_err(|m| refused(self.name, m))?;
        let mut out = vec![0.0; self.len];
        if self.len == 0 {
            return Ok(out);
        }
        // A view of the vector's memory, filled by the array's own `set`;
        // nothing allocates between the view and the copy.
        let view = unsafe { Float64Array::view_mut_raw(out.as_mut_ptr(), self.len) };
        let copied = Reflect::get(&view, &"set".into())
            .ok()
            .and_then(|f| f.dyn_into::<Function>().ok())
            .map(|set| set.call2(&view, self.array, &JsValue::from(0)));
        match copied {
            Some(Ok(_)) => Ok(out),
            Some(Err(e)) => Err(refused(
                self.name,
                format!("cannot be read: {}", thrown(&e)),
            )),
            None => Err(refused(self.name, "cannot be read")),
        }
    }
}

/// A length check: exactly `want` values.
pub(super) fn exactly(want: usize, what: &str) -> impl FnOnce(usize) -> Result<(), String> + '_ {
    move |n| {
        if n == want {
            Ok(())
        } else {
            Err(format!("{n} values; allowed: {want} ({what})"))
        }
    }
}

/// A length check: from `min` to `max` values.
pub(super) fn between(min: usize, max: usize) -> impl FnOnce(usize) -> Result<(), String> {
    move |n| {
        if (min..=max).contains(&n) {
            Ok(())
        } else {
            Err(format!("{n} values; allowed: {min} to {max}"))
        }
    }
}
