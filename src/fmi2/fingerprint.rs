//! The GUID as a fingerprint of the model description: the first 128 bits of
//! the SHA-256 of the description written with a placeholder GUID, formatted
//! as `{8-4-4-4-12}`. Same interface, same GUID; any change, a new one.
//! Also compiled into `build.rs`.

use sha2::{Digest, Sha256};

/// What the description holds in place of the GUID while it is hashed.
pub const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// The GUID of a description written with [`GUID_PLACEHOLDER`].
pub fn guid_of(text_with_placeholder: &str) -> String {
    let digest = Sha256::digest(text_with_placeholder.as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}
