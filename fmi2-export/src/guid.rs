//! The model's GUID: a name-based UUID derived from the content of the model
//! description, never from a clock.
//!
//! It is the SHA-256 of the modelDescription.xml rendered with an empty GUID,
//! so any change that shows in the XML (a variable, a unit, a start value, a
//! capability, a description, the generator version) gives a new GUID, and the
//! binary (which computes it at fmi2Instantiate from the same table) and the
//! XML can only agree when they come from the same source. The first 16 bytes
//! of the hash are formatted as an RFC 9562 version-8 ("custom") UUID in braces.

use sha2::{Digest, Sha256};

use crate::model::ModelInfo;

/// `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}`, lower-case hex.
pub fn guid(info: &ModelInfo) -> Result<String, String> {
    let canonical = crate::xml::render(info, "")?;
    Ok(format_uuid(
        &Sha256::digest(canonical.as_bytes()).as_slice()[..16],
    ))
}

pub(crate) fn format_uuid(hash: &[u8]) -> String {
    let mut b = [0u8; 16];
    b.copy_from_slice(hash);
    b[6] = (b[6] & 0x0f) | 0x80; // version 8
    b[8] = (b[8] & 0x3f) | 0x80; // RFC 9562 variant
    let hex: String = b.iter().map(|x| format!("{x:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::format_uuid;

    #[test]
    fn uuid_form() {
        let g = format_uuid(&[0xff; 16]);
        assert_eq!(g, "{ffffffff-ffff-8fff-bfff-ffffffffffff}");
        assert_eq!(g.len(), 38);
    }
}
