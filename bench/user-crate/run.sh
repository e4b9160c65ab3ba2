#!/usr/bin/env bash
# The user-crate benchmark: builds this crate four ways and prints one table per build.
#   bash bench/user-crate/run.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
for lto in release release-lto; do
    for cpu in x86-64 x86-64-v3; do
        RUSTFLAGS="-C target-cpu=$cpu" CARGO_TARGET_DIR="target/$cpu" cargo build --quiet --profile "$lto"
        "target/$cpu/$lto/user-crate-bench" "profile $lto, -C target-cpu=$cpu"
        echo
    done
done
