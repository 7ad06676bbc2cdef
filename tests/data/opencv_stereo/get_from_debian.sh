#!/bin/sh
# Copy OpenCV's stereo calibration samples from Debian's opencv-doc package into this folder and
# check them against SHA256SUMS (see README.md). Needs apt-get and dpkg; writes only here and in a
# temporary folder.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
apt-get download opencv-doc=4.6.0+dfsg-12
dpkg -x opencv-doc_4.6.0+dfsg-12_all.deb root
data=root/usr/share/doc/opencv-doc/examples/data
for side in left right; do
  for i in 01 02 03 04 05 06 07 08 09 11 12 13 14; do cp "$data/$side$i.jpg" "$here/"; done
done
cp "$data/left_intrinsics.yml" "$data/intrinsics.yml" "$data/stereo_calib.xml" "$here/"
cp root/usr/share/doc/opencv-doc/copyright "$here/debian-copyright.txt"
cd "$here" && sha256sum -c SHA256SUMS
