#!/usr/bin/env bash
# The firmware test, called by .ci/run (and runnable by hand from anywhere):
#   1. installs what it needs, once: the thumbv7em-none-eabihf target, QEMU, a size tool;
#   2. builds the firmware in release: the link itself is the panic-free check;
#   3. shows that check is live: with a deliberate panicking path the link must fail;
#   4. builds it with the generated methods only and with none, for the code-size figure;
#   5. runs it under QEMU (mps2-an386, Cortex-M4F, counting instructions) with a timeout:
#      exit 0 only if the firmware's own checks passed;
#   5b. builds the same firmware for a Cortex-M3 without an FPU (thumbv7m-none-eabi) and runs it
#      on QEMU's mps2-an385;
#   6. compares every value both printed with the host's f64 result (examples/firmware_compare.rs)
#      and prints the f32 accuracy test's numbers.
set -euo pipefail

FIRMWARE="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(cd "$FIRMWARE/../.." && pwd)"
TARGET=thumbv7em-none-eabihf
# The second MCU class: a Cortex-M3 without an FPU, run on QEMU's mps2-an385.
M3_TARGET=thumbv7m-none-eabi
# The firmware has its own workspace and target directory, whatever the caller's is.
FW_TARGET_DIR="$FIRMWARE/target"
ELF="$FW_TARGET_DIR/$TARGET/release/jacobian-firmware"
OUTPUT="$FW_TARGET_DIR/qemu-output.txt"
QEMU_TIMEOUT=120

step() { printf '\n== firmware: %s\n' "$*"; }

# --- 1. tools --------------------------------------------------------------------------
step "tools"
for t in "$TARGET" "$M3_TARGET"; do
    if ! rustup target list --installed | grep -qx "$t"; then
        rustup target add "$t"
    fi
done
packages=()
command -v qemu-system-arm >/dev/null || packages+=(qemu-system-arm)
if command -v llvm-size >/dev/null; then
    SIZE=llvm-size NM=llvm-nm
elif command -v arm-none-eabi-size >/dev/null; then
    SIZE=arm-none-eabi-size NM=arm-none-eabi-nm
else
    packages+=(binutils-arm-none-eabi)
    SIZE=arm-none-eabi-size NM=arm-none-eabi-nm
fi
if ((${#packages[@]})); then
    # CI runs as root; by hand, run this once with sudo or install the packages yourself.
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
fi
qemu-system-arm --version | head -n1

cd "$FIRMWARE"
fw_cargo() { CARGO_TARGET_DIR="$FW_TARGET_DIR" cargo "$@"; }

text_size() { "$SIZE" -A "$1" | awk '$1 == ".text" { print $2 }'; }

# --- 2. the firmware, and the panic-free check ------------------------------------------
step "build (release; the link fails if any panicking path survived)"
fw_cargo build --release
cp "$ELF" "$FW_TARGET_DIR/firmware.elf"
full=$(text_size "$FW_TARGET_DIR/firmware.elf")

# --- 3. the check is live ---------------------------------------------------------------
step "panic-free check is live (a build with a deliberate panicking path must not link)"
if fw_cargo build --release --features panic-canary >"$FW_TARGET_DIR/canary.log" 2>&1; then
    echo "FAIL: the panic-canary build linked: the panic-free check is not working" >&2
    exit 1
fi
if ! grep -q "the firmware has a panicking path" "$FW_TARGET_DIR/canary.log"; then
    echo "FAIL: the panic-canary build failed for another reason:" >&2
    tail -n 30 "$FW_TARGET_DIR/canary.log" >&2
    exit 1
fi
echo "ok: the canary's panicking path is rejected at link time"

# Every generated method of both arms (the size probe's calls), the UR5's triangular solve and
# a calibrated arm's run-time LU (feature lu-path),
# without the test firmware's printing and checks (which are not written for "z").
step "panic-free at every opt-level: the generated methods, the UR5's triangular solve, a run-time LU (Calibrated6) and the IK solver"
for level in 3 s z; do
    CARGO_PROFILE_RELEASE_OPT_LEVEL=$level CARGO_TARGET_DIR="$FW_TARGET_DIR/opt-$level" \
        cargo build --quiet --release --no-default-features --features lu-path
    echo "ok: opt-level $level links (no panicking path)"
done

# --- 4. code size -----------------------------------------------------------------------
step "code size (.text; the size builds print nothing but one number)"
fw_cargo build --release --no-default-features --features kinematics
cp "$ELF" "$FW_TARGET_DIR/firmware-kinematics.elf"
fw_cargo build --release --no-default-features
cp "$ELF" "$FW_TARGET_DIR/firmware-baseline.elf"
probe=$(text_size "$FW_TARGET_DIR/firmware-kinematics.elf")
base=$(text_size "$FW_TARGET_DIR/firmware-baseline.elf")
echo "test firmware (values, checks, timing):          $full bytes"
echo "start-up + semihosting + number printing:        $base bytes"
echo "the same + every method of TwoLink and Puma560:  $probe bytes"
echo "the generated kinematics add:                    $((probe - base)) bytes"
echo "their largest parts (bytes; methods::<arm>::<method> is the generated method, some inline the robot's own):"
"$NM" --size-sort -S -C --radix=d "$FW_TARGET_DIR/firmware-kinematics.elf" \
    | awk '$3 ~ /^[tT]$/ { size = $2 + 0; $1 = $2 = $3 = ""; sub(/^ +/, ""); sub(/::h[0-9a-f]+$/, ""); print size, $0 }' \
    | grep -E 'methods::|robots::|lu_solve|lu_inverse|sincosf|__cortex_m_rt_main|df3' | sort -n | tail -n 14

# --- 5. run under QEMU ------------------------------------------------------------------
step "run under QEMU (mps2-an386, instruction counting on, timeout ${QEMU_TIMEOUT}s)"
start=$(date +%s%N)
status=0
timeout "$QEMU_TIMEOUT" qemu-system-arm -machine mps2-an386 -display none -monitor none -serial none \
    -semihosting-config enable=on,target=native -icount shift=0 -kernel "$FW_TARGET_DIR/firmware.elf" \
    <"/dev/null" >"$OUTPUT" || status=$?
end=$(date +%s%N)
grep -E '^(#|check .* FAIL|FAIL|PASS)' "$OUTPUT" || true  # the value lines are in $OUTPUT
echo "QEMU exited with $status after $(((end - start) / 1000000)) ms; $(wc -l <"$OUTPUT") lines in $OUTPUT"
if [ "$status" -ne 0 ]; then
    [ "$status" -eq 124 ] && echo "FAIL: the firmware did not finish within ${QEMU_TIMEOUT}s" >&2
    echo "FAIL: the firmware reported failure (exit status $status)" >&2
    exit 1
fi

# --- 5b. the same firmware on a Cortex-M3 (no FPU: every float in software) --------------
step "Cortex-M3: build for $M3_TARGET and run under QEMU (mps2-an385)"
fw_cargo build --release --target "$M3_TARGET"
M3_OUTPUT="$FW_TARGET_DIR/qemu-output-m3.txt"
status=0
timeout "$QEMU_TIMEOUT" qemu-system-arm -machine mps2-an385 -display none -monitor none -serial none \
    -semihosting-config enable=on,target=native -icount shift=0 \
    -kernel "$FW_TARGET_DIR/$M3_TARGET/release/jacobian-firmware" <"/dev/null" >"$M3_OUTPUT" || status=$?
grep -E '^(#|check .* FAIL|FAIL|PASS)' "$M3_OUTPUT" || true
if [ "$status" -ne 0 ]; then
    echo "FAIL: the Cortex-M3 firmware reported failure (exit status $status)" >&2
    exit 1
fi

# --- 6. the host's f64 values -----------------------------------------------------------
step "compare with the host's f64 results (Cortex-M4F, then Cortex-M3)"
cd "$ROOT"
cargo run --quiet --example firmware_compare -- "$OUTPUT"
cargo run --quiet --example firmware_compare -- "$M3_OUTPUT"

step "f32 accuracy over 10,000 random PUMA 560 configurations"
cargo test --quiet --test f32_accuracy -- --nocapture
