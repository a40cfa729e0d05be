//! FMU states (fmi2GetFMUstate & co., FMI 2.0.4 section 2.1.8): in-memory
//! snapshots and their serialized form.
//!
//! A snapshot is a boxed copy of the instance's [`Run`]: the model (its `Clone`),
//! every value, the clock, the state-machine state. It does not hold logging
//! settings or the master's callbacks, so it can be restored into any instance
//! of the same model; its first two words (a magic and the model's `TypeId`)
//! are checked before it is trusted.
//!
//! Serialized layout (little-endian), `FORMAT_VERSION` 1:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `FMI2STAT` |
//! | 4 | format version |
//! | 4 + G | GUID length, GUID (UTF-8) |
//! | 4 x 4 | counts: Real, Integer, Boolean values, model state words (f64) |
//! | 4 | state, dirty, stopTimeDefined, fixedStepDefined (one byte each) |
//! | 5 x 8 | time, startTime, stopTime, lastSuccessfulTime, fixed step (f64) |
//! | 8 n_r + 4 n_i + n_b + 8 n_m | Real, Integer, Boolean values, model state |
//! | 32 | SHA-256 of all bytes before it |
//!
//! Deserialization reads through a bounds-checked cursor, so truncated, extended,
//! corrupted or foreign data is rejected with a message, never read past its end.

use std::any::TypeId;

use sha2::{Digest, Sha256};

use crate::instance::{Run, copy_values};
use crate::model::{Model, Values};
use crate::state::State;

pub(crate) const SNAPSHOT_MAGIC: u64 = u64::from_le_bytes(*b"FMI2SNAP");
const SERIAL_MAGIC: [u8; 8] = *b"FMI2STAT";
const FORMAT_VERSION: u32 = 1;
const CHECKSUM_LEN: usize = 32;

/// What an `fmi2FMUstate` points to.
#[repr(C)]
pub(crate) struct Snapshot<M: Model> {
    pub magic: u64,
    pub type_id: TypeId,
    pub run: Run<M>,
}

impl<M: Model> Snapshot<M> {
    pub(crate) fn new(run: &Run<M>) -> Box<Snapshot<M>> {
        Box::new(Snapshot {
            magic: SNAPSHOT_MAGIC,
            type_id: TypeId::of::<M>(),
            run: run.clone(),
        })
    }

    /// Overwrites an existing snapshot, reusing its buffers.
    pub(crate) fn store(&mut self, run: &Run<M>) {
        let dst = &mut self.run;
        dst.model.clone_from(&run.model);
        copy_values(&mut dst.values, &run.values);
        Clock::of(run).restore(dst);
    }

    /// Validates a pointer the master hands back.
    ///
    /// # Safety
    /// `p` must be null or point to at least 24 readable bytes (true for any
    /// pointer fmi2GetFMUstate returned, freed ones excepted: a use after
    /// fmi2FreeFMUstate cannot be detected reliably).
    pub(crate) unsafe fn from_ptr<'a>(
        p: *mut std::ffi::c_void,
    ) -> Result<&'a mut Snapshot<M>, &'static str> {
        if p.is_null() {
            return Err("the FMU state pointer is null");
        }
        // SAFETY: per the contract the first two fields are readable; they are
        // read as plain data before the rest is interpreted.
        let (magic, type_id) = unsafe {
            let s = p.cast::<Snapshot<M>>();
            (
                std::ptr::addr_of!((*s).magic).read_unaligned(),
                std::ptr::addr_of!((*s).type_id).read_unaligned(),
            )
        };
        if magic != SNAPSHOT_MAGIC {
            return Err(
                "the pointer is not an FMU state of this FMU (wrong magic; freed or foreign)",
            );
        }
        if type_id != TypeId::of::<M>() {
            return Err("the FMU state belongs to a different model");
        }
        // SAFETY: magic and type id identify a live Snapshot<M> created by this code.
        Ok(unsafe { &mut *p.cast::<Snapshot<M>>() })
    }
}

fn model_words<M: Model>(model: &M) -> Vec<f64> {
    let mut words = Vec::new();
    model.serialize_state(&mut words);
    words
}

/// The serialized form of a snapshot.
pub(crate) fn serialize<M: Model>(run: &Run<M>, guid: &str) -> Vec<u8> {
    let words = model_words(&run.model);
    let v = &run.values;
    let mut out = Vec::with_capacity(
        8 + 4
            + 4
            + guid.len()
            + 16
            + 4
            + 40
            + 8 * v.real.len()
            + 4 * v.integer.len()
            + v.boolean.len()
            + 8 * words.len()
            + 32,
    );
    let u32_of = |n: usize| u32::try_from(n).unwrap_or(u32::MAX).to_le_bytes();
    out.extend_from_slice(&SERIAL_MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&u32_of(guid.len()));
    out.extend_from_slice(guid.as_bytes());
    for n in [v.real.len(), v.integer.len(), v.boolean.len(), words.len()] {
        out.extend_from_slice(&u32_of(n));
    }
    out.extend_from_slice(&[
        run.state.to_byte(),
        u8::from(run.dirty),
        u8::from(run.stop_time.is_some()),
        u8::from(run.fixed_step.is_some()),
    ]);
    for x in [
        run.time,
        run.start_time,
        run.stop_time.unwrap_or(0.0),
        run.last_successful_time,
        run.fixed_step.unwrap_or(0.0),
    ] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    v.real
        .iter()
        .for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    v.integer
        .iter()
        .for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    v.boolean.iter().for_each(|&b| out.push(u8::from(b)));
    words
        .iter()
        .for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    let digest = Sha256::digest(&out);
    out.extend_from_slice(digest.as_slice());
    out
}

struct Cursor<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.data.len())
            .ok_or_else(|| {
                format!(
                    "truncated: {what} needs {n} bytes at offset {}, the data has {}",
                    self.pos,
                    self.data.len()
                )
            })?;
        let s = &self.data[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        Ok(self
            .take(N, what)?
            .try_into()
            .expect("take returns N bytes"))
    }
    fn u32(&mut self, what: &str) -> Result<usize, String> {
        Ok(u32::from_le_bytes(self.array(what)?) as usize)
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array(what)?))
    }
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.array::<1>(what)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("{what} must be 0 or 1, got {b}")),
        }
    }
}

/// The counts of the header: Real, Integer and Boolean values, model state words.
struct Counts {
    real: usize,
    integer: usize,
    boolean: usize,
    model: usize,
}

/// The state-machine state, the dirty flag and the clock of a [`Run`].
struct Clock {
    state: State,
    dirty: bool,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    fixed_step: Option<f64>,
}

impl Clock {
    fn of<M: Model>(run: &Run<M>) -> Clock {
        Clock {
            state: run.state,
            dirty: run.dirty,
            time: run.time,
            start_time: run.start_time,
            stop_time: run.stop_time,
            last_successful_time: run.last_successful_time,
            fixed_step: run.fixed_step,
        }
    }

    fn restore<M: Model>(self, run: &mut Run<M>) {
        run.state = self.state;
        run.dirty = self.dirty;
        run.time = self.time;
        run.start_time = self.start_time;
        run.stop_time = self.stop_time;
        run.last_successful_time = self.last_successful_time;
        run.fixed_step = self.fixed_step;
    }
}

/// Parses serialized bytes back into a [`Run`] of a fresh model.
pub(crate) fn deserialize<M: Model>(
    data: &[u8],
    guid: &str,
    start_values: &Values,
) -> Result<Run<M>, String> {
    let mut c = Cursor { data, pos: 0 };
    let counts = read_header(&mut c, guid, start_values)?;
    // Total length follows from the header; check it and the checksum before
    // interpreting the payload.
    check_length_and_checksum(data, c.pos, &counts)?;
    let clock = read_clock(&mut c)?;

    let mut run = Run::<M>::fresh(start_values);
    read_values(&mut c, &mut run.values)?;
    let mut words = Vec::with_capacity(counts.model);
    for _ in 0..counts.model {
        words.push(c.f64("a model state word")?);
    }
    run.model
        .deserialize_state(&words, &run.values)
        .map_err(|e| format!("the model rejected its state: {e:?}"))?;
    clock.restore(&mut run);
    Ok(run)
}

/// Magic, format version, GUID and counts: the data is a state of this FMU
/// with as many values as this model has.
fn read_header(c: &mut Cursor<'_>, guid: &str, start_values: &Values) -> Result<Counts, String> {
    if c.array::<8>("the magic")? != SERIAL_MAGIC {
        return Err("not a serialized FMU state of this export layer (wrong magic)".into());
    }
    let version = u32::from_le_bytes(c.array("the format version")?);
    if version != FORMAT_VERSION {
        return Err(format!(
            "format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let guid_len = c.u32("the GUID length")?;
    let their_guid = c.take(guid_len, "the GUID")?;
    if their_guid != guid.as_bytes() {
        return Err(format!(
            "the state belongs to the FMU with GUID {}, this FMU's GUID is {guid}",
            String::from_utf8_lossy(their_guid)
        ));
    }
    let counts = Counts {
        real: c.u32("the Real count")?,
        integer: c.u32("the Integer count")?,
        boolean: c.u32("the Boolean count")?,
        model: c.u32("the model state count")?,
    };
    let (n_r, n_i, n_b) = (counts.real, counts.integer, counts.boolean);
    let expected = (
        start_values.real.len(),
        start_values.integer.len(),
        start_values.boolean.len(),
    );
    if (n_r, n_i, n_b) != expected {
        return Err(format!(
            "the state holds {n_r}/{n_i}/{n_b} Real/Integer/Boolean values, this model has {expected:?}"
        ));
    }
    Ok(counts)
}

/// The data is exactly as long as a header of `header_len` bytes with these
/// counts describes, and its checksum matches.
fn check_length_and_checksum(data: &[u8], header_len: usize, n: &Counts) -> Result<(), String> {
    let body = n
        .real
        .checked_mul(8)
        .zip(n.integer.checked_mul(4))
        .zip(n.model.checked_mul(8))
        .and_then(|((r, i), m)| {
            (header_len + 4 + 40)
                .checked_add(r)?
                .checked_add(i)?
                .checked_add(n.boolean)?
                .checked_add(m)
        });
    let Some(total) = body.and_then(|b| b.checked_add(CHECKSUM_LEN)) else {
        return Err("the counts in the header overflow".into());
    };
    if data.len() != total {
        return Err(format!(
            "the header describes {total} bytes, got {} ({})",
            data.len(),
            if data.len() < total {
                "truncated"
            } else {
                "trailing bytes"
            }
        ));
    }
    let (payload, checksum) = data.split_at(total - CHECKSUM_LEN);
    if Sha256::digest(payload).as_slice() != checksum {
        return Err("checksum mismatch: the data is corrupted".into());
    }
    Ok(())
}

/// The state byte, the flags and the five times.
fn read_clock(c: &mut Cursor<'_>) -> Result<Clock, String> {
    let state_byte = c.array::<1>("the state")?[0];
    let state =
        State::from_byte(state_byte).ok_or_else(|| format!("invalid state byte {state_byte}"))?;
    if state == State::Fatal {
        return Err("a state saved in `fatal` cannot be restored".into());
    }
    let dirty = c.flag("the dirty flag")?;
    let stop_defined = c.flag("stopTimeDefined")?;
    let fixed_defined = c.flag("the fixed-step flag")?;
    let time = c.f64("time")?;
    let start_time = c.f64("startTime")?;
    let stop_time = c.f64("stopTime")?;
    let last_successful_time = c.f64("lastSuccessfulTime")?;
    let fixed_step = c.f64("the fixed step")?;
    Ok(Clock {
        state,
        dirty,
        time,
        start_time,
        stop_time: stop_defined.then_some(stop_time),
        last_successful_time,
        fixed_step: fixed_defined.then_some(fixed_step),
    })
}

/// The Real, Integer and Boolean values, into `values` (sized by the model).
fn read_values(c: &mut Cursor<'_>, values: &mut Values) -> Result<(), String> {
    for x in values.real.iter_mut() {
        *x = c.f64("a Real value")?;
    }
    for x in values.integer.iter_mut() {
        *x = i32::from_le_bytes(c.array("an Integer value")?);
    }
    for x in values.boolean.iter_mut() {
        *x = c.flag("a Boolean value")?;
    }
    Ok(())
}
