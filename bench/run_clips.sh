# Sourced by the bench scripts that run the real binary on the same clips
# (bench/opencv_threads.sh, bench/compare_builds.sh): `clips` holds one
# "name|monocle run options" entry per clip present, from the repository root.
# shellcheck shell=bash
data=../shared/data
clips=("sample|--source tests/data/sample/video.avi --imu tests/data/sample/imu.csv --camera tests/data/sample/camera.yaml")
[ -f "$data/cup_plain_wall/cup.mp4" ] && clips+=("cup_plain_wall|--source $data/cup_plain_wall/cup.mp4")
[ -d "$data/visp_cube_floor/frames" ] && clips+=("visp_cube_floor|--source $data/visp_cube_floor/frames --fps 25 --pitch -45")
