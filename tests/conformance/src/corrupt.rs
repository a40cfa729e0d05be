//! Damaged serialized FMU states, the same for the FMI 2.0 and the FMI 3.0
//! suite (both libraries serialize through fmi2-export/src/fmustate.rs; the
//! 3.0 one with the instantiationToken where 2.0 has the GUID): every
//! truncation, trailing bytes, one flipped bit in every byte and random
//! multi-byte corruptions, and crafted data with a valid checksum (wrong
//! counts, flags, lengths, identity, version; non-finite model words). Each
//! case is (description, bytes); the suites deserialize them through their
//! API and assert what they must.

use sha2::{Digest, Sha256};

use crate::budget;
use crate::rng::Rng;

pub type Case = (String, Vec<u8>);

/// Every truncation length (a stride under valgrind), then 1, 7 and 64
/// trailing zero bytes.
pub fn truncations(bytes: &[u8]) -> Vec<Case> {
    let stride = budget::count(1, 17);
    let mut cases: Vec<Case> = (0..bytes.len())
        .step_by(stride)
        .map(|len| {
            (
                format!("truncated to {len} of {}", bytes.len()),
                bytes[..len].to_vec(),
            )
        })
        .collect();
    for extra in [1usize, 7, 64] {
        let mut longer = bytes.to_vec();
        longer.extend(std::iter::repeat_n(0u8, extra));
        cases.push((format!("{extra} trailing bytes"), longer));
    }
    cases
}

/// One random bit in every byte (a stride under valgrind), then `random`
/// random multi-bit corruptions anywhere (1 to 8 bytes each). Seeded by the
/// length, so a run replays.
pub fn bit_flips(bytes: &[u8], random: usize) -> Vec<Case> {
    let mut rng = Rng::new(0xF11F ^ bytes.len() as u64);
    let stride = budget::count(1, 23);
    let mut cases = Vec::new();
    for pos in (0..bytes.len()).step_by(stride) {
        let mut b = bytes.to_vec();
        b[pos] ^= 1 << rng.below(8);
        cases.push((format!("bit flip in byte {pos}"), b));
    }
    for _ in 0..random {
        let mut b = bytes.to_vec();
        for _ in 0..1 + rng.below(8) {
            let pos = rng.below(b.len());
            b[pos] ^= (1 + rng.below(255)) as u8;
        }
        cases.push(("random corruption".into(), b));
    }
    cases
}

/// The serialized layout of fmi2-export (fmustate.rs, format version 1):
/// magic, version, GUID (or token), four counts, four flag bytes, five f64,
/// the values, the model words, SHA-256. Crafting data with a valid checksum
/// tests the checks behind it; a master (or an attacker) can compute a
/// SHA-256 too.
pub struct Layout {
    pub counts: usize,
    pub flags: usize,
    pub payload_end: usize,
}

pub fn layout(bytes: &[u8]) -> Layout {
    assert_eq!(
        &bytes[..8],
        b"FMI2STAT",
        "serialized layout changed: update src/corrupt.rs with fmi2-export/src/fmustate.rs"
    );
    assert_eq!(
        u32::from_le_bytes(bytes[8..12].try_into().unwrap()),
        1,
        "format version changed"
    );
    let g = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let counts = 16 + g;
    Layout {
        counts,
        flags: counts + 16,
        payload_end: bytes.len() - 32,
    }
}

/// The data with its SHA-256 recomputed.
pub fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let end = b.len() - 32;
    let digest = Sha256::digest(&b[..end]);
    b[end..].copy_from_slice(&digest);
    b
}

/// Crafted data with a valid checksum but impossible contents: every count
/// changed, every flag byte out of range, a model word removed, another
/// identity (GUID or token), another format version.
pub fn crafted(bytes: &[u8]) -> Vec<Case> {
    let l = layout(bytes);
    let set_u32 =
        |b: &mut Vec<u8>, at: usize, v: u32| b[at..at + 4].copy_from_slice(&v.to_le_bytes());
    let mut cases: Vec<Case> = Vec::new();
    for (k, name) in ["Real", "Integer", "Boolean", "model-state"]
        .iter()
        .enumerate()
    {
        for v in [0u32, 1, u32::MAX, u32::MAX / 8] {
            let mut b = bytes.to_vec();
            let at = l.counts + 4 * k;
            let old = u32::from_le_bytes(b[at..at + 4].try_into().unwrap());
            if v == old {
                continue;
            }
            set_u32(&mut b, at, v);
            cases.push((format!("{name} count {old} -> {v}"), reseal(b)));
        }
    }
    for (k, name) in ["state", "dirty flag", "stopTimeDefined", "fixed-step flag"]
        .iter()
        .enumerate()
    {
        for v in [2u8, 6, 7, 0xFF] {
            if k == 0 && v == 2 {
                continue; // 2 = stepComplete, a valid state
            }
            let mut b = bytes.to_vec();
            b[l.flags + k] = v;
            cases.push((format!("{name} byte {v}"), reseal(b)));
        }
    }
    // A model state one word short (the counts still say the old number of
    // words, so the length no longer matches), and a wrong GUID.
    let mut short = bytes.to_vec();
    short.drain(l.payload_end - 8..l.payload_end);
    cases.push(("a model word removed".into(), reseal(short)));
    let mut guid = bytes.to_vec();
    guid[17] ^= 0x01;
    cases.push(("another GUID".into(), reseal(guid)));
    let mut version = bytes.to_vec();
    set_u32(&mut version, 8, 2);
    cases.push(("format version 2".into(), reseal(version)));
    cases
}

/// Every `stride`-th model word set to NaN and to +inf, resealed: an FMU may
/// accept such a state, but must then never report NaN with OK from it.
pub fn non_finite_model_words(bytes: &[u8], stride: usize) -> Vec<Case> {
    let l = layout(bytes);
    let n_words =
        u32::from_le_bytes(bytes[l.counts + 12..l.counts + 16].try_into().unwrap()) as usize;
    let words_at = l.payload_end - 8 * n_words;
    let mut cases = Vec::new();
    for w in (0..n_words).step_by(stride) {
        for x in [f64::NAN, f64::INFINITY] {
            let mut b = bytes.to_vec();
            b[words_at + 8 * w..words_at + 8 * w + 8].copy_from_slice(&x.to_le_bytes());
            cases.push((format!("model word {w} = {x}"), reseal(b)));
        }
    }
    cases
}

/// The [`non_finite_model_words`] cases of `bytes` (every `stride`-th word)
/// that lie: `restore_and_step`
/// deserializes a case, restores it and steps, and returns the outputs it
/// read with OK after a step with OK (else `None`); a case lies if they hold
/// a NaN.
pub fn nan_lies(
    bytes: &[u8],
    stride: usize,
    mut restore_and_step: impl FnMut(&[u8]) -> Option<Vec<f64>>,
) -> Vec<String> {
    non_finite_model_words(bytes, stride)
        .into_iter()
        .filter(|(_, b)| restore_and_step(b).is_some_and(|out| out.iter().any(|y| y.is_nan())))
        .map(|(what, _)| what)
        .collect()
}
