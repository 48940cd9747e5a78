//! The fuzz targets of `tests/fuzz` (cargo-fuzz/libFuzzer, run for minutes outside CI; see
//! docs/fmu.md#guarantees) driven in-process by a small deterministic mutation fuzzer, so
//! that every `cargo test` runs thousands of mutated serialized states and JSON rotor
//! specifications: bit flips, byte overwrites with boundary values, truncations,
//! insertions, duplications and splices of the seeds (the committed corpus and freshly
//! serialized states). `HGR_FUZZ_SCALE` scales the counts (default 40,000 mutated states, 3,000 mutated
//! specifications).

#[path = "../fuzz/targets.rs"]
mod targets;

/// xorshift64*: deterministic, no dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const INTERESTING: [&[u8]; 12] = [
    &[0],
    &[0xff],
    &[0x7f],
    &[0x80],
    &[0xff, 0xff, 0xff, 0xff],
    &[0, 0, 0, 0x80],
    &[0, 0, 0, 0, 0, 0, 0xf8, 0x7f],                   // NaN
    &[0, 0, 0, 0, 0, 0, 0xf0, 0x7f],                   // +inf
    &[0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xef, 0x7f], // f64::MAX
    &[0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff],
    b"1e999",
    b"-0",
];

fn mutate(rng: &mut Rng, seeds: &[Vec<u8>], input: &mut Vec<u8>) {
    for _ in 0..1 + rng.below(4) {
        let len = input.len();
        match rng.below(8) {
            7 => {
                // JSON-aware: replace the digits of a number by a boundary value
                let digit = |b: u8| b.is_ascii_digit() || b == b'.' || b == b'e' || b == b'-';
                if let Some(i) = (0..len)
                    .map(|k| (rng.below(len) + k) % len)
                    .find(|&i| input[i].is_ascii_digit())
                {
                    let (mut a, mut b) = (i, i);
                    while a > 0 && digit(input[a - 1]) {
                        a -= 1;
                    }
                    while b < len && digit(input[b]) {
                        b += 1;
                    }
                    const NUMBERS: [&str; 12] = [
                        "0",
                        "-1",
                        "1",
                        "2",
                        "3",
                        "1e308",
                        "-1e308",
                        "1e-308",
                        "0.5",
                        "17",
                        "100000",
                        "4294967296",
                    ];
                    input.splice(a..b, NUMBERS[rng.below(NUMBERS.len())].bytes());
                }
            }
            0 if len > 0 => {
                let i = rng.below(len);
                input[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                input[i] = rng.next() as u8;
            }
            2 => {
                let v = INTERESTING[rng.below(INTERESTING.len())];
                let i = rng.below(len + 1);
                for (k, &b) in v.iter().enumerate() {
                    if i + k < input.len() {
                        input[i + k] = b;
                    } else {
                        input.push(b);
                    }
                }
            }
            3 if len > 0 => input.truncate(rng.below(len)),
            4 => {
                let i = rng.below(len + 1);
                let n = 1 + rng.below(16);
                let bytes: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
                input.splice(i..i, bytes);
            }
            5 if len > 1 => {
                let a = rng.below(len);
                let b = a + rng.below(len - a).min(64);
                let chunk = input[a..b].to_vec();
                let i = rng.below(input.len() + 1);
                input.splice(i..i, chunk);
            }
            _ => {
                let other = &seeds[rng.below(seeds.len())];
                if !other.is_empty() {
                    let a = rng.below(other.len());
                    let i = rng.below(len + 1);
                    input.truncate(i);
                    input.extend_from_slice(&other[a..]);
                }
            }
        }
    }
}

/// `default` executions, scaled by `HGR_FUZZ_SCALE` (e.g. 10 for a longer run).
fn iterations(default: usize) -> usize {
    let scale: f64 = std::env::var("HGR_FUZZ_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    (default as f64 * scale) as usize
}

fn corpus(name: &str) -> Vec<Vec<u8>> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz/corpus")
        .join(name);
    let mut v: Vec<Vec<u8>> = std::fs::read_dir(&dir)
        .map(|d| {
            d.flatten()
                .map(|e| std::fs::read(e.path()).unwrap())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn fuzz(name: &str, seeds: Vec<Vec<u8>>, target: fn(&[u8]) -> u8, seed: u64, n: usize) {
    assert!(!seeds.is_empty());
    let mut rng = Rng(seed);
    let started = std::time::Instant::now();
    let n = iterations(n);
    for s in &seeds {
        target(s);
    }
    let mut depth = [0usize; 3];
    for k in 0..n {
        let mut input = seeds[k % seeds.len()].clone();
        mutate(&mut rng, &seeds, &mut input);
        depth[target(&input) as usize] += 1;
    }
    eprintln!(
        "{name}: {} executions in {:.1} s; of the mutants {} refused at once, {} accepted, {} went through",
        n + seeds.len(),
        started.elapsed().as_secs_f64(),
        depth[0],
        depth[1],
        depth[2]
    );
    assert!(depth[2] > 0, "{name}: no mutant reached the model");
}

#[test]
fn fuzz_deserialize_state_in_process() {
    let states = targets::seed_states();
    let mut seeds = corpus("deserialize_state");
    for s in &states {
        // raw bytes (mode byte 0) and the payload in a valid envelope (mode byte 1)
        seeds.push([&[0u8][..], s].concat());
        seeds.push([&[1u8][..], &targets::payload_of(s)].concat());
    }
    fuzz(
        "deserialize_state",
        seeds,
        targets::deserialize_state,
        0x9e37_79b9_7f4a_7c15,
        40_000,
    );
}

#[test]
fn fuzz_spec_json_in_process() {
    let mut seeds = corpus("spec_json");
    seeds.push(
        std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/resources/paper_case.json"
        ))
        .unwrap(),
    );
    fuzz(
        "spec_json",
        seeds,
        targets::spec_json,
        0xd1b5_4a32_d192_ed03,
        3_000,
    );
}

/// Writes the seed corpus of `tests/fuzz/corpus/deserialize_state` (run with
/// `HGR_WRITE_SEEDS=1` after a change of the state format).
#[test]
fn write_seed_corpus_on_request() {
    if std::env::var_os("HGR_WRITE_SEEDS").is_none() {
        return;
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz/corpus/deserialize_state");
    std::fs::create_dir_all(&dir).unwrap();
    for (i, s) in targets::seed_states().iter().enumerate() {
        std::fs::write(dir.join(format!("raw_{i}")), [&[0u8][..], s].concat()).unwrap();
        std::fs::write(
            dir.join(format!("payload_{i}")),
            [&[1u8][..], &targets::payload_of(s)].concat(),
        )
        .unwrap();
    }
}
