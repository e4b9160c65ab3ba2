#!/bin/bash
# What a user's Cargo.toml profile setting costs on a clean build and saves on each rebuild
# that re-expands robot! (touching the user's source): a crate outside the workspace with
# the PUMA 560 and the Panda (scripts/profile-settings-robots.rs), built with no setting,
# with `[profile.dev.build-override] opt-level = 3`, and with
# `[profile.dev.package.jacobian-macros] opt-level = 3`. Prints seconds; the README's
# "Compile time" quotes a run.
set -e
repo=$(cd "$(dirname "$0")/.." && pwd)
root=${TMPDIR:-/tmp}/jacobian-profile-settings
for setting in none build-override package; do
  dir=$root/user-$setting
  rm -rf $dir; mkdir -p $dir/src
  cat > $dir/Cargo.toml <<TOML
[package]
name = "user"
version = "0.1.0"
edition = "2021"

[dependencies]
jacobian = { path = "$repo/runtime" }

[workspace]
TOML
  case $setting in
    build-override) printf '\n[profile.dev.build-override]\nopt-level = 3\n' >> $dir/Cargo.toml ;;
    package) printf '\n[profile.dev.package.jacobian-macros]\nopt-level = 3\n' >> $dir/Cargo.toml ;;
  esac
  cp "$repo/scripts/profile-settings-robots.rs" $dir/src/main.rs
  cd $dir
  export CARGO_TARGET_DIR=$dir/target
  s=$(date +%s.%N); cargo build -q 2>/dev/null; e=$(date +%s.%N)
  clean=$(echo "$e - $s" | bc)
  total=0
  for i in 1 2 3; do
    touch src/main.rs
    s=$(date +%s.%N); cargo build -q 2>/dev/null; e=$(date +%s.%N)
    total=$(echo "$total + $e - $s" | bc)
  done
  echo "$setting clean=$clean rebuild_avg=$(echo "scale=2; $total / 3" | bc)"
done
