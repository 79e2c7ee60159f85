#!/bin/sh
# target-qemu.sh MACHINE SECONDS ELF [QEMU-ARG...] - runs a bare-metal image
# on an emulated MPS2 board (mps2-an500: Cortex-M7, mps2-an386: Cortex-M4F)
# with semihosting (output here, the exit status of main back) and no
# network, display or serial device; killed after SECONDS.  Extra
# arguments go to qemu-system-arm (for example -icount shift=0,sleep=off).
# Exit status: the image's, or 124 on the timeout.  A run that does not end
# with status 0 adds one line "FAIL target: ..." saying why (a fault: the
# image printed its registers above it).
set -u
m=$1; secs=$2; elf=$3; shift 3
if [ ! -f "$elf" ]; then
    echo "FAIL target: no image $elf"; exit 2
fi
timeout -k 5 "$secs" "${QEMU_ARM:-qemu-system-arm}" -M "$m" -nographic -monitor none \
    -serial none -net none -semihosting-config enable=on,target=native \
    "$@" -kernel "$elf" </dev/null
rc=$?
case $rc in
    0) ;;
    124|137) echo "FAIL target: $elf on $m did not end within $secs s (killed)" ;;
    13[1-9]|14[0-9]|15[0-9]|16[0-9]|17[0-9])
        echo "FAIL target: $elf on $m: fault (exception $((rc - 128)); registers above)" ;;
    *) echo "FAIL target: $elf on $m ended with status $rc" ;;
esac
exit $rc
