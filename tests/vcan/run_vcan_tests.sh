#!/usr/bin/env bash
# Runs test binaries that need a kernel CAN stack with vcan interfaces vcan0..vcan31.
#   run_vcan_tests.sh --cache DIR [--with PROGRAM]... TEST_BINARY...
# --with: a program the tests start as a separate process (pactd, the emulator); in the VM it
# goes next to the tests, with its shared libraries, and is not run as a test itself.
# On a host whose kernel has vcan, natively (as root). Otherwise inside a small qemu VM with
# Debian's stock kernel, which has vcan as a module: the kernel package is downloaded (not
# installed) with apt-get and unpacked into DIR; its uncompressed ELF is booted directly (PVH
# entry) with an initramfs of busybox, the CAN modules, ip and the tests with their shared
# libraries (two vCPUs: the emulator and the firmware run side by side). The guest's /init reports through qemu's isa-debug-exit device and a marker line.
set -euo pipefail

CACHE=""
if [ "${1:-}" = "--cache" ]; then CACHE="$2"; shift 2; fi
HELPERS=()
while [ "${1:-}" = "--with" ]; do HELPERS+=("$2"); shift 2; done
[ $# -gt 0 ] && [ -n "$CACHE" ] || { echo "usage: $0 --cache DIR TEST..." >&2; exit 2; }
TESTS=("$@")
INTERFACES=()
for i in $(seq 0 31); do INTERFACES+=("vcan$i"); done  # the experiment's map at 1 kHz uses 32
say() { printf 'vcan: %s\n' "$*" >&2; }

native_vcan() {
  [ "$(id -u)" -eq 0 ] || return 1
  ip link show vcan0 >/dev/null 2>&1 && return 0
  modprobe vcan 2>/dev/null || true
  ip link add dev vcan0 type vcan 2>/dev/null
}

if native_vcan; then
  say "this kernel has vcan: running natively"
  for i in "${INTERFACES[@]}"; do
    ip link show "$i" >/dev/null 2>&1 || ip link add dev "$i" type vcan
    ip link set "$i" up
  done
  rc=0
  for t in "${TESTS[@]}"; do "$t" || rc=1; done
  exit $rc
fi

# --- The VM's kernel, once per cache folder -------------------------------------------------
mkdir -p "$CACHE"
CACHE="$(cd "$CACHE" && pwd)"
if [ ! -f "$CACHE/vmlinux" ]; then
  pkg="$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/{print $2; exit}')"
  [ -n "$pkg" ] || { say "cannot find the package linux-image-amd64 depends on (apt-get update?)"; exit 1; }
  say "downloading $pkg (unpacked into ${CACHE}, not installed)"
  rm -rf "$CACHE/pkg" "$CACHE/root" && mkdir -p "$CACHE/pkg"
  (cd "$CACHE/pkg" && apt-get download "$pkg" >/dev/null 2>&1) ||
    { say "apt-get download $pkg failed"; exit 1; }
  dpkg -x "$CACHE"/pkg/*.deb "$CACHE/root"
  vmlinuz="$(ls "$CACHE"/root/boot/vmlinuz-*)"
  # The bzImage carries the kernel ELF as an XZ stream: booting the ELF skips the guest's own
  # decompression (seconds under emulation).
  python3 - "$vmlinuz" "$CACHE/vmlinux.tmp" <<'PY'
import lzma, sys
data = open(sys.argv[1], "rb").read()
start = data.find(b"\xfd7zXZ\x00")
elf = lzma.LZMADecompressor(format=lzma.FORMAT_XZ).decompress(data[start:])
assert start >= 0 and elf[:4] == b"\x7fELF", "no XZ-compressed ELF in " + sys.argv[1]
open(sys.argv[2], "wb").write(elf)
PY
  mv "$CACHE/vmlinux.tmp" "$CACHE/vmlinux"
  basename "$vmlinuz" | sed 's/^vmlinuz-//' >"$CACHE/version"
fi
version="$(cat "$CACHE/version")"

# Copies a program and the shared libraries ldd names into the tree at $1.
copy_with_libs() {
  local tree="$1" prog="$2" dest="$3"
  mkdir -p "$tree/$(dirname "$dest")"
  cp "$prog" "$tree/$dest"
  { ldd "$prog" 2>/dev/null || true; } | { grep -oE '/[^ ]+' || true; } | while read -r lib; do
    [ -f "$lib" ] || continue
    mkdir -p "$tree/$(dirname "$lib")"
    [ -f "$tree/$lib" ] || cp -L "$lib" "$tree/$lib"
  done
}

# --- The base archive: busybox, the CAN modules, ip, /init (rebuilt each run: it is quick) ----
{
  base="$CACHE/base" && rm -rf "$base" && mkdir -p "$base"/{bin,proc,sys,dev,tmp}
  cp "$(command -v busybox)" "$base/bin/busybox"
  { ldd "$base/bin/busybox" 2>&1 || true; } | grep -q 'not a dynamic' ||
    { say "busybox is not static (install busybox-static)"; exit 1; }
  for m in drivers/net/can/dev/can-dev net/can/can drivers/net/can/vcan net/can/can-raw; do
    src="$CACHE/root/lib/modules/$version/kernel/$m.ko"
    [ -f "$src" ] || src="$src.xz"
    mkdir -p "$base/modules"
    cp "$src" "$base/modules/"
  done
  copy_with_libs "$base" "$(command -v ip)" /sbin/ip
  cat >"$base/init" <<'INIT'
#!/bin/busybox sh
/bin/busybox --install -s /bin
mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev
for m in can-dev can vcan can-raw; do
  f=/modules/$m.ko; [ -f $f ] || { xz -d $f.xz; }
  insmod $f || echo "vcan: insmod $m failed"
done
for n in $(seq 0 31); do /sbin/ip link add dev vcan$n type vcan && /sbin/ip link set vcan$n up; done
rc=0
for t in $(cat /tests/list); do
  echo "vcan: running $t"
  /tests/$t || rc=1
done
echo "PACT-VCAN-RESULT rc=$rc"
printf "\\$(printf %o $rc)" | dd of=/dev/port bs=1 seek=244 count=1 2>/dev/null
sleep 5
INIT
  chmod +x "$base/init"
  (cd "$base" && find . | cpio -o -H newc 2>/dev/null | gzip -1) >"$CACHE/base.cpio.gz"
}

# --- The tests archive, every run ---------------------------------------------------------
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/tree/tests"
for t in "${TESTS[@]}"; do
  copy_with_libs "$work/tree" "$t" "/tests/$(basename "$t")"
  basename "$t" >>"$work/tree/tests/list"
done
for h in "${HELPERS[@]}"; do copy_with_libs "$work/tree" "$h" "/tests/$(basename "$h")"; done
(cd "$work/tree" && find . | cpio -o -H newc 2>/dev/null | gzip -1) >"$work/tests.cpio.gz"
cat "$CACHE/base.cpio.gz" "$work/tests.cpio.gz" >"$work/initrd.gz"

say "booting Debian's $version under qemu (software emulation)"
rc=0
timeout "${PACT_VCAN_VM_TIMEOUT:-600}" qemu-system-x86_64 -m 1024 -smp 2 -kernel "$CACHE/vmlinux" \
  -initrd "$work/initrd.gz" -append "console=ttyS0 quiet panic=-1" -nographic -no-reboot \
  -nic none -device isa-debug-exit,iobase=0xf4,iosize=0x04 >"$work/console.log" 2>&1 || rc=$?
cat "$work/console.log"
if ! grep -q 'PACT-VCAN-RESULT rc=0' "$work/console.log"; then
  say "the tests failed in the VM (qemu exit status $rc; 1 means the guest reported success)"
  exit 1
fi
[ $rc -eq 1 ] || { say "qemu exit status $rc, expected 1 (isa-debug-exit with 0)"; exit 1; }
say "all tests passed in the VM"
