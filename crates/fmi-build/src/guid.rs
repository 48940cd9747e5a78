//! GUID of the modelDescription: a content hash of `modelDescription.xml` with its
//! `guid` attribute blanked, so the GUID is a pure function of the rest of the file.
//!
//! The build scripts (through [`crate::generate`]), the host tools' packager and GUID rewrite
//! and the drift tests use this one code, so they cannot disagree. The hash is FNV-1a 128
//! (change detection, not security): 128 bits are exactly a GUID, and the algorithm fits in
//! ten lines without a crate.

/// The attribute whose value is blanked before hashing (first occurrence only, which
/// is the `fmiModelDescription` start tag).
const GUID_ATTR: &str = " guid=\"";

/// FNV-1a, 128-bit (offset basis and prime from the FNV reference).
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    const PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;
    let mut h = OFFSET;
    for &b in bytes {
        h ^= u128::from(b);
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// Byte range of the guid attribute's value in `xml`, if it has one.
pub fn guid_value_range(xml: &str) -> Option<std::ops::Range<usize>> {
    let start = xml.find(GUID_ATTR)? + GUID_ATTR.len();
    let len = xml[start..].find('"')?;
    Some(start..start + len)
}

/// The guid attribute's value as written in `xml`.
pub fn written_guid(xml: &str) -> Option<&str> {
    guid_value_range(xml).map(|r| &xml[r])
}

/// `xml` with the guid value removed and line endings normalised to `\n`.
pub fn blanked(xml: &str) -> String {
    let mut s = match guid_value_range(xml) {
        Some(r) => {
            let mut s = String::with_capacity(xml.len());
            s.push_str(&xml[..r.start]);
            s.push_str(&xml[r.end..]);
            s
        }
        None => xml.to_owned(),
    };
    if s.contains('\r') {
        s = s.replace("\r\n", "\n");
    }
    s
}

/// The GUID the file must carry: `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` of the hash.
pub fn computed_guid(xml: &str) -> String {
    let h = fnv1a_128(blanked(xml).as_bytes());
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// `xml` with its guid attribute set to the computed GUID (what `fmi-tools guid` writes).
pub fn with_computed_guid(xml: &str) -> Option<String> {
    let r = guid_value_range(xml)?;
    let guid = computed_guid(xml);
    let mut s = String::with_capacity(xml.len() + guid.len());
    s.push_str(&xml[..r.start]);
    s.push_str(&guid);
    s.push_str(&xml[r.end..]);
    Some(s)
}

/// The commands that rewrite the guid, quoted in every drift message.
pub const REGENERATE_HINT: &str = "rewrite the guid attribute with `bash fmu_scripts/regenerate.sh` \
     (the rotor and the DC motor; it also writes docs/variables.md)";
