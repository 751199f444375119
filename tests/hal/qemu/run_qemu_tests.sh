#!/usr/bin/env bash
# The HAL's qemu test bed (runtime-hal-dds.md §4.6): boots Debian 12's generic kernel in qemu
# (software emulation, no KVM needed) with a busybox initramfs, loads can, can-raw, can-dev, vcan,
# evdev and uinput, creates vcan0 (CAN FD MTU), and runs hal_vm_tests there against can-utils and
# uinput devices, and `vmsim run` of the shipped rig scenarios (--vmsim, --scenarios: the binary
# and scenarios/ go into the guest as /bin/vmsim and /scenarios). Exits 0 only when the guest
# reports that every test passed; a missing tool, a failed download, a boot failure or a timeout
# fails loudly, naming the cause.
#
#   run_qemu_tests.sh --tests BIN --devices BIN --work DIR [--vmsim BIN --scenarios DIR]
#                     [--filter GTEST_FILTER] [--timeout S]
#
# The kernel package (about 70 MB) is downloaded with apt-get once and kept in
#   ${VMSIM_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/vmsim}/qemu-kernel
# (or give one with VMSIM_QEMU_KERNEL_DEB=/path/linux-image-6.1.0-N-amd64_*.deb).
set -euo pipefail

die() {
  echo "FAIL: hal qemu test bed: $*" >&2
  exit 1
}

tests="" devices="" vmsim="" scenarios="" work="" filter="" qemu_timeout=100
while [ $# -gt 0 ]; do
  case "$1" in
    --tests) tests="$2"; shift 2 ;;
    --devices) devices="$2"; shift 2 ;;
    --vmsim) vmsim="$2"; shift 2 ;;
    --scenarios) scenarios="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --filter) filter="$2"; shift 2 ;;
    --timeout) qemu_timeout="$2"; shift 2 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
[ -x "$tests" ] || die "--tests: '$tests' is not an executable (build hal_vm_tests)"
[ -x "$devices" ] || die "--devices: '$devices' is not an executable (build vmsim-devices)"
[ -n "$work" ] || die "--work DIR is required"
[ -z "$vmsim" ] || [ -x "$vmsim" ] || die "--vmsim: '$vmsim' is not an executable (build vmsim)"
[ -z "$vmsim" ] || [ -d "$scenarios" ] || die "--vmsim needs --scenarios DIR (the repository's scenarios/)"
start=$(date +%s)

# --- tools (ci/setup installs them from ci/packages/hal.txt) ----------------------------------
for tool in qemu-system-x86_64 cpio gzip dpkg-deb tar flock cansend canplayer candump ldd objcopy; do
  command -v "$tool" >/dev/null || die "'$tool' not found: run ci/setup (ci/packages/hal.txt)"
done
busybox=/bin/busybox
[ -x "$busybox" ] || die "$busybox not found: run ci/setup (package busybox-static)"
{ ldd "$busybox" 2>&1 || true; } | grep -q "not a dynamic executable" ||
  die "$busybox is not statically linked: install busybox-static (ci/setup)"

# --- the kernel: cached, else downloaded once ---------------------------------------------------
cache="${VMSIM_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/vmsim}/qemu-kernel"
mkdir -p "$cache"
exec 9>"$cache/.lock"
flock 9 || die "cannot lock $cache"  # two builds (release, asan) may fill the cache at once
deb="${VMSIM_QEMU_KERNEL_DEB:-}"
if [ -z "$deb" ]; then
  deb=$(ls -1 "$cache"/linux-image-6.1.0-*-amd64_*.deb 2>/dev/null | sort -V | tail -n 1 || true)
fi
if [ -z "$deb" ]; then
  resolve() { apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-6/ {print $2; exit}'; }
  pkg=$(resolve)
  if [ -z "$pkg" ] && [ "$(id -u)" -eq 0 ]; then
    echo "hal qemu: apt lists have no linux-image-amd64; running apt-get update" >&2
    apt-get update -qq || true
    pkg=$(resolve)
  fi
  [ -n "$pkg" ] || die "cannot resolve Debian's generic kernel (apt-cache depends linux-image-amd64 found nothing; run apt-get update)"
  echo "hal qemu: downloading $pkg into $cache (once; about 70 MB)" >&2
  (cd "$cache" && apt-get download -q -o APT::Sandbox::User=root "$pkg" >"$cache/download.log" 2>&1) || {
    cat "$cache/download.log" >&2
    die "apt-get download $pkg failed (is Debian's archive reachable?)"
  }
  deb=$(ls -1 "$cache"/"$pkg"_*.deb 2>/dev/null | tail -n 1 || true)
  [ -n "$deb" ] || die "apt-get download $pkg left no .deb in $cache"
  find "$cache" -maxdepth 1 -name 'linux-image-*.deb' ! -path "$deb" -delete  # keep one kernel
fi
[ -f "$deb" ] || die "kernel package '$deb' does not exist"
kpkg=$(dpkg-deb -f "$deb" Package) || die "'$deb' is not a Debian package"
kver=${kpkg#linux-image-}
case "$kver" in
  *-cloud-amd64) die "$kpkg is the cloud flavour: it has neither CAN nor uinput; use the generic one" ;;
esac
kdir="$cache/$kver"
modules="net/can/can net/can/can-raw drivers/net/can/dev/can-dev drivers/net/can/vcan drivers/input/evdev drivers/input/misc/uinput"
if [ ! -f "$kdir/vmlinuz" ]; then
  tmp=$(mktemp -d "$cache/extract.XXXXXX")
  patterns=("./boot/vmlinuz-$kver")
  for m in $modules; do patterns+=("./lib/modules/$kver/kernel/$m.ko*"); done
  dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$tmp" --wildcards "${patterns[@]}" ||
    die "cannot extract the kernel and modules from $deb"
  mkdir -p "$tmp/out"
  mv "$tmp/boot/vmlinuz-$kver" "$tmp/out/vmlinuz"
  for m in $modules; do
    f=$(ls "$tmp/lib/modules/$kver/kernel/$m".ko* 2>/dev/null | head -n 1)
    [ -n "$f" ] || die "$kpkg has no module $m"
    case "$f" in
      *.xz) xz -dc "$f" >"$tmp/out/$(basename "$m").ko" ;;
      *.zst) zstd -dqc "$f" >"$tmp/out/$(basename "$m").ko" ;;
      *) cp "$f" "$tmp/out/$(basename "$m").ko" ;;
    esac
  done
  rm -rf "$kdir"
  mv "$tmp/out" "$kdir"
  rm -rf "$tmp"
fi

flock -u 9

# --- the initramfs ------------------------------------------------------------------------------
root="$work/root"
rm -rf "$root"
mkdir -p "$root"/{bin,proc,sys,dev,tmp,etc,lib/modules}
cp "$busybox" "$root/bin/busybox"
for applet in sh mount insmod ip sleep cat echo poweroff mkdir ls rm; do ln -s busybox "$root/bin/$applet"; done
copy_with_libs() {
  cp -L "$1" "$root/bin/$2"
  { ldd "$1" 2>/dev/null || true; } | awk '/=> \// {print $3} /^\t\/[^ ]+ \(/ {print $1}' | while read -r lib; do
    if [ ! -e "$root$lib" ]; then
      mkdir -p "$root$(dirname "$lib")"
      cp -L "$lib" "$root$lib"
    fi
  done
}
copy_with_libs "$tests" hal_vm_tests
copy_with_libs "$devices" vmsim-devices
if [ -n "$vmsim" ]; then
  copy_with_libs "$vmsim" vmsim
  cp -r "$scenarios" "$root/scenarios"
fi
# Without their debug information the binaries are a fraction of the size, less to pack and for the
# emulated guest to unpack. A sanitizer's report in the guest still names the functions; its
# addresses resolve to lines with addr2line on the binaries in the build folder.
for b in hal_vm_tests vmsim-devices ${vmsim:+vmsim}; do objcopy --strip-debug "$root/bin/$b"; done
for t in cansend canplayer candump; do copy_with_libs "$(command -v $t)" $t; done
for m in $modules; do cp "$kdir/$(basename "$m").ko" "$root/lib/modules/"; done
# The sanitizers' options go into the guest; a ThreadSanitizer suppressions file goes with them.
tsan_options=${TSAN_OPTIONS:-}
if [[ "$tsan_options" =~ (^|:)suppressions=([^:]+) ]]; then
  supp=${BASH_REMATCH[2]}
  [ -f "$supp" ] || die "TSAN_OPTIONS names the suppressions file '$supp', which does not exist"
  cp "$supp" "$root/etc/tsan_suppressions.txt"
  tsan_options=${tsan_options/suppressions=$supp/suppressions=/etc/tsan_suppressions.txt}
fi
{
  printf 'export ASAN_OPTIONS=%q\n' "${ASAN_OPTIONS:-}"
  printf 'export UBSAN_OPTIONS=%q\n' "${UBSAN_OPTIONS:-}"
  printf 'export TSAN_OPTIONS=%q\n' "$tsan_options"
  printf 'GTEST_ARGS=%q\n' "${filter:+--gtest_filter=$filter}"
} >"$root/etc/test.env"
cat >"$root/init" <<'EOF'
#!/bin/sh
export PATH=/bin HOME=/tmp
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mount -t tmpfs tmp /tmp
for m in can can-raw can-dev vcan evdev uinput; do
  insmod /lib/modules/$m.ko || echo "VMSIM_QEMU_SETUP_FAILED insmod $m"
done
ip link add dev vcan0 type vcan && ip link set vcan0 mtu 72 && ip link set vcan0 up ||
  echo "VMSIM_QEMU_SETUP_FAILED vcan0"
. /etc/test.env
echo "VMSIM_QEMU_GUEST_READY uptime $(cat /proc/uptime)"
/bin/hal_vm_tests --gtest_color=no $GTEST_ARGS
echo "VMSIM_QEMU_RC=$?"
poweroff -f
EOF
chmod +x "$root/init"
(cd "$root" && find . | cpio -o -H newc --quiet | gzip -1 >"$work/initrd.gz") || die "cannot build the initramfs"

# --- boot ---------------------------------------------------------------------------------------
# Software emulation by default: it needs nothing from the host. KVM only on request
# (VMSIM_QEMU_ACCEL=kvm): on nested-virtualisation hosts a present /dev/kvm can hang the guest
# before its first console line (seen on this project's CI machines).
# -cpu max: the generated models use AVX2 and FMA (x86-64-v3), which TCG emulates since qemu 7.2.
accel=(-accel tcg -cpu max)
if [ "${VMSIM_QEMU_ACCEL:-tcg}" = kvm ]; then
  [ -w /dev/kvm ] || die "VMSIM_QEMU_ACCEL=kvm but /dev/kvm is not writable"
  accel=(-accel kvm -cpu host)
fi
log="$work/console.log"
echo "hal qemu: booting $kpkg ($(du -h "$work/initrd.gz" | cut -f1) initramfs, ${accel[*]})" >&2
set +e
timeout -k 5 "$qemu_timeout" qemu-system-x86_64 "${accel[@]}" -m 1024 -smp 1 -nodefaults -display none \
  -serial stdio -no-reboot -kernel "$kdir/vmlinuz" -initrd "$work/initrd.gz" \
  -append "console=ttyS0 quiet loglevel=3 panic=-1" </dev/null 2>&1 | tr -d '\r' | tee "$log"
qemu_rc=${PIPESTATUS[0]}
set -e
elapsed=$(( $(date +%s) - start ))
[ "$qemu_rc" -ne 124 ] && [ "$qemu_rc" -ne 137 ] ||
  die "qemu did not finish within ${qemu_timeout} s (console: $log)"
[ "$qemu_rc" -eq 0 ] || die "qemu exited with $qemu_rc (console: $log)"
if grep -q "VMSIM_QEMU_SETUP_FAILED" "$log"; then die "guest set-up failed: $(grep -m1 VMSIM_QEMU_SETUP_FAILED "$log")"; fi
grep -q "VMSIM_QEMU_GUEST_READY" "$log" || die "the guest never reached the tests (kernel or initramfs problem; console: $log)"
rc=$(grep -a -o 'VMSIM_QEMU_RC=[0-9]*' "$log" | tail -n 1 | cut -d= -f2)
[ -n "$rc" ] || die "the tests did not finish in the guest (crash? console: $log)"
[ "$rc" -eq 0 ] || die "hal_vm_tests failed in the guest (exit $rc) after ${elapsed} s"
echo "hal qemu: all VM tests passed in ${elapsed} s ($kpkg, $(grep -a -o '\[  PASSED  \] [0-9]* tests' "$log" | tail -n 1))"
