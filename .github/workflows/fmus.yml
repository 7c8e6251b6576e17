# The release path of the FMUs: each unit built on Linux, Windows and macOS
# (`cargo xtask fmus`, one binaries/<platform>/ each), merged into FMUs that
# hold all three (`cargo xtask fmus --merge`), and the FMPy tests run on each
# platform against the merged FMUs. The commands are the ones used locally.
name: fmus

on:
  push:
    branches: [main]
    tags: ["v*"]
  pull_request:
  workflow_dispatch:

jobs:
  build:
    strategy:
      fail-fast: false
      matrix:
        os: [ubuntu-latest, windows-latest, macos-latest]
    runs-on: ${{ matrix.os }}
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: Swatinem/rust-cache@v2
      - name: Build and package the units for this platform
        run: cargo xtask fmus
      # One folder of <ModelIdentifier>.fmu per platform: what --merge takes.
      - uses: actions/upload-artifact@v4
        with:
          name: fmus-${{ runner.os }}
          path: target/fmus/*.fmu
          if-no-files-found: error

  merge:
    needs: build
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: Swatinem/rust-cache@v2
      # Each artifact into a folder of its own name: per-platform/fmus-Linux, ...
      - uses: actions/download-artifact@v4
        with:
          pattern: fmus-*
          path: per-platform
      - name: Merge the three platforms' FMUs
        run: >-
          cargo xtask fmus --merge
          per-platform/fmus-Linux per-platform/fmus-Windows per-platform/fmus-macOS
          --out target/fmus-merged
      - uses: actions/upload-artifact@v4
        with:
          name: fmus
          path: target/fmus-merged/*.fmu
          if-no-files-found: error

  test:
    needs: merge
    strategy:
      fail-fast: false
      matrix:
        os: [ubuntu-latest, windows-latest, macos-latest]
    runs-on: ${{ matrix.os }}
    defaults:
      run:
        shell: bash
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - uses: Swatinem/rust-cache@v2
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      # Where `cargo xtask fmus` puts them: the systems/*.toml the tests
      # run name their FMUs as ../target/fmus/<ModelIdentifier>.fmu.
      - uses: actions/download-artifact@v4
        with:
          name: fmus
          path: target/fmus
      # The orchestrator the tests compare FMPy with, and the merge they test.
      - name: Build agvsim and xtask
        run: cargo build --quiet -p agvsim -p xtask
      - name: Install the FMPy test requirements
        run: python -m pip install --disable-pip-version-check -r tests/requirements.txt
      - name: FMPy tests against the merged FMUs
        env:
          AGVSIM_FMU_DIR: ${{ github.workspace }}/target/fmus
          AGVSIM_BIN: ${{ github.workspace }}/target/debug/agvsim${{ runner.os == 'Windows' && '.exe' || '' }}
          AGVSIM_XTASK: ${{ github.workspace }}/target/debug/xtask${{ runner.os == 'Windows' && '.exe' || '' }}
        run: python -m pytest -q tests
