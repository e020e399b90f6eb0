//! The FMU-state byte format of every model: self-contained, pointer-free,
//! versioned and checksummed.
//!
//! Layout: postcard encoding of a header `{ magic "CSFMUST2", format version,
//! model GUID }`, the instance's [`Clock`] and the model's saved values, then
//! the 32-byte SHA-256 of everything before it. Decoding checks the checksum
//! first (so any changed bit is refused), then the header (bytes of another
//! model or version are refused), then the clock; the model checks its own
//! values when it restores them.

use sha2::{Digest, Sha256};

use crate::generic::clock::Clock;
use crate::generic::engine::Engine;

const MAGIC: [u8; 8] = *b"CSFMUST2";
/// Incremented whenever [`Clock`], a model's saved values or the layout
/// change. 3: the clock and the model's values are framed separately; 4: the
/// compressor keeps its shell inputs, every model its RMS integrals as lists;
/// 5: the clock holds the interface (Model Exchange or Co-Simulation), the
/// engines their values, motion and modes; 6: the clock holds the FMI version.
pub const FORMAT_VERSION: u32 = 6;
/// Length of the trailing checksum.
const CHECKSUM_BYTES: usize = 32;
/// No state of these FMUs is longer (the compressor's takes about 600 bytes);
/// longer input is refused before it is copied.
pub const MAX_STATE_BYTES: usize = 4096;

#[derive(serde::Serialize, serde::Deserialize)]
struct Header<'a> {
    magic: [u8; 8],
    version: u32,
    guid: &'a str,
}

/// Bytes that restore `clock` and `saved` in any instance of the model of
/// `guid` served by the engine `E`.
pub fn encode<E: Engine>(guid: &str, clock: &Clock, saved: &E::Saved) -> Result<Vec<u8>, String> {
    let header = Header {
        magic: MAGIC,
        version: FORMAT_VERSION,
        guid,
    };
    let mut bytes = postcard::to_allocvec(&(header, clock, saved))
        .map_err(|e| format!("cannot encode the state: {e}"))?;
    let checksum = Sha256::digest(&bytes);
    bytes.extend_from_slice(&checksum);
    if bytes.len() > MAX_STATE_BYTES {
        return Err(format!(
            "the state takes {} bytes, more than the format's {MAX_STATE_BYTES}",
            bytes.len()
        ));
    }
    Ok(bytes)
}

/// Reads bytes made by [`encode`] for the model of `guid`, refusing anything else.
pub fn decode<E: Engine>(guid: &str, bytes: &[u8]) -> Result<(Clock, E::Saved), String> {
    if bytes.len() > MAX_STATE_BYTES {
        return Err(format!(
            "{} bytes are not an FMU state of this FMU (at most {MAX_STATE_BYTES})",
            bytes.len()
        ));
    }
    let Some(split) = bytes.len().checked_sub(CHECKSUM_BYTES) else {
        return Err(format!(
            "{} bytes are not an FMU state of this FMU (too short)",
            bytes.len()
        ));
    };
    let (body, checksum) = bytes.split_at(split);
    if Sha256::digest(body).as_slice() != checksum {
        return Err(
            "corrupted FMU state: the SHA-256 checksum does not match the bytes".to_string(),
        );
    }
    let (header, rest): (Header, &[u8]) = postcard::take_from_bytes(body)
        .map_err(|_| "not an FMU state of this FMU (unreadable header)".to_string())?;
    if header.magic != MAGIC {
        return Err("not an FMU state of this FMU (wrong magic)".to_string());
    }
    if header.version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {} is not this FMU's {FORMAT_VERSION}",
            header.version
        ));
    }
    if header.guid != guid {
        return Err(format!(
            "FMU state of GUID {} does not belong to this FMU ({guid})",
            header.guid
        ));
    }
    let (state, rest): ((Clock, E::Saved), &[u8]) =
        postcard::take_from_bytes(rest).map_err(|e| format!("corrupted FMU state: {e}"))?;
    if !rest.is_empty() {
        return Err(format!(
            "corrupted FMU state: {} trailing bytes",
            rest.len()
        ));
    }
    state
        .0
        .check()
        .map_err(|why| format!("corrupted FMU state: {why}"))?;
    Ok(state)
}
