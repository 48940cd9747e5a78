# Builds the rotor's cdylib on Linux, Windows and macOS, merges the three into one
# HelicalGearRotor.fmu and HelicalGearRotor-fmi3.fmu (fmi-tools package --binary, docs/fmu.md#platforms)
# and runs the FMPy tests of tests/python/test_fmu.py against the 2.0 FMU, and a validation
# and a short run of the 3.0 FMU, on each of the three systems.
# UNTESTED: written without access to GitHub's hosted runners; the local CI is .ci/run,
# which does not call this workflow.
name: platforms

# Manual runs only until it has run once on the hosted runners.
on:
  workflow_dispatch:

jobs:
  cdylib:
    strategy:
      fail-fast: false
      matrix:
        include:
          - os: ubuntu-latest
            platform: linux64
            file: libhelical_gear_rotor.so
          - os: windows-latest
            platform: win64
            file: helical_gear_rotor.dll
          - os: macos-latest
            platform: darwin64
            file: libhelical_gear_rotor.dylib
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
        with:
          # macOS: one universal dylib for Intel and Apple silicon (FMI 2.0 has one darwin64).
          targets: ${{ matrix.os == 'macos-latest' && 'x86_64-apple-darwin,aarch64-apple-darwin' || '' }}
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Build the release cdylib
        if: matrix.os != 'macos-latest'
        shell: bash
        run: |
          cargo build --release -p helical-gear-rotor --lib
          mkdir -p out && cp "target/release/${{ matrix.file }}" out/
      - name: Build the universal release cdylib
        if: matrix.os == 'macos-latest'
        run: |
          cargo build --release -p helical-gear-rotor --lib --target x86_64-apple-darwin
          cargo build --release -p helical-gear-rotor --lib --target aarch64-apple-darwin
          mkdir -p out
          lipo -create -output "out/${{ matrix.file }}" \
            "target/x86_64-apple-darwin/release/${{ matrix.file }}" \
            "target/aarch64-apple-darwin/release/${{ matrix.file }}"
      - uses: actions/upload-artifact@v4
        with:
          name: cdylib-${{ matrix.platform }}
          path: out/${{ matrix.file }}
          if-no-files-found: error

  fmu:
    needs: cdylib
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: actions/download-artifact@v4
        with:
          pattern: cdylib-*
          path: cdylibs
      - name: Package the three binaries into one FMU, FMI 2.0 and FMI 3.0
        run: |
          for fmi in "" -fmi3; do
            cargo run --release --quiet -p fmi-tools -- package ${fmi:+--fmi3} \
              --lib cdylibs/cdylib-linux64/libhelical_gear_rotor.so \
              --binary win64=cdylibs/cdylib-win64/helical_gear_rotor.dll \
              --binary darwin64=cdylibs/cdylib-darwin64/libhelical_gear_rotor.dylib \
              --out "fmu/HelicalGearRotor$fmi.fmu"
          done
          unzip -l fmu/HelicalGearRotor.fmu
          unzip -l fmu/HelicalGearRotor-fmi3.fmu
      - uses: actions/upload-artifact@v4
        with:
          name: HelicalGearRotor.fmu
          path: fmu/HelicalGearRotor*.fmu
          if-no-files-found: error

  fmpy:
    needs: fmu
    strategy:
      fail-fast: false
      matrix:
        os: [ubuntu-latest, windows-latest, macos-latest]
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/download-artifact@v4
        with:
          name: HelicalGearRotor.fmu
          path: fmu
      - name: Install FMPy, NumPy and pytest (the versions pinned for the local tests)
        shell: bash
        run: |
          grep -E '^(fmpy|pytest|numpy)==' fmu_scripts/requirements.txt > fmpy-requirements.txt
          python -m pip install -r fmpy-requirements.txt
      - name: FMPy tests against the merged FMU
        shell: bash
        env:
          HGR_FMU: ${{ github.workspace }}/fmu/HelicalGearRotor.fmu
        run: python -m pytest -q tests/python/test_fmu.py
      - name: The merged FMI 3.0 FMU validates and simulates in FMPy
        shell: bash
        run: |
          python - <<'PY'
          from fmpy import simulate_fmu
          from fmpy.validation import validate_fmu
          fmu = "fmu/HelicalGearRotor-fmi3.fmu"
          assert validate_fmu(fmu) == [], validate_fmu(fmu)
          r = simulate_fmu(fmu, stop_time=0.01, output_interval=1e-3, output=["mesh.force"])
          assert len(r) == 11 and abs(r["mesh.force"]).max() > 0
          PY
