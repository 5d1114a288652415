#!/bin/busybox sh
# /init of the UML guest: load the modules (CAN, veth, netem), mount the host's / read-only
# under a tmpfs overlay, bring up lo and vcan0, run the job in a chroot, leave its exit
# status in the job directory (mounted read-write) and power off.
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev 2>/dev/null
for a in $(cat /proc/cmdline); do
  case "$a" in satyrr_job=*) JOB="${a#satyrr_job=}" ;; esac
done
for m in $(cat /modules/order); do
  insmod "/modules/$m" || echo "guest: insmod $m failed"
done
mount -t hostfs -o / -r none /host
mount -t tmpfs tmpfs /ovl
mkdir -p /ovl/upper /ovl/work
mount -t overlay overlay -o lowerdir=/host,upperdir=/ovl/upper,workdir=/ovl/work /newroot
mount -t proc proc /newroot/proc
mount -t sysfs sys /newroot/sys
mount -t devtmpfs dev /newroot/dev
mkdir -p /newroot/dev/pts /newroot/dev/shm
mount -t devpts devpts /newroot/dev/pts
mount -t tmpfs shm /newroot/dev/shm
mount -t tmpfs tmp /newroot/tmp
mkdir -p "/newroot$JOB"
mount -t hostfs -o "$JOB" none "/newroot$JOB"
ip link set lo up
IP=$(cat "/newroot$JOB/ip_path")
if chroot /newroot "$IP" link add dev vcan0 type vcan && chroot /newroot "$IP" link set vcan0 up; then
  echo "guest: vcan0 up"
  chroot /newroot /bin/bash "$JOB/cmd.sh" >"/newroot$JOB/out.log" 2>&1
  echo $? >"/newroot$JOB/rc"
else
  echo "guest: could not create vcan0" | tee "/newroot$JOB/out.log"
  echo 97 >"/newroot$JOB/rc"
fi
sync
poweroff -f
