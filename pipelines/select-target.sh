#!/usr/bin/env bash
# Target selection from the ground: sends one command of the selection
# protocol (docs/ground-station.md) to the board's mcvtselect, in one UDP
# datagram.
#
#   pipelines/select-target.sh --board HOST:PORT [--frame-time US] (--box x,y,w,h | --point x,y | --cancel)
#
# --frame-time: the capture time of the frame the box was drawn on, in
#   microseconds since 1970 UTC, as the frame's KLV carries it (the
#   "capture-time" of ground-station.sh's --json lines); 0 (the default):
#   the newest frame the board has.
# --box x,y,w,h: start the track on this box (the video's pixels);
#   --point x,y: on a box of the board's point-box-size around it;
#   --cancel: stop the track.
set -euo pipefail

die() { echo "select-target.sh: $*" >&2; exit 1; }
usage() { sed -n '6p' "$0" | sed 's/^#   /usage: /'; }

board= frame_time=0 command=
num='-?[0-9]+(\.[0-9]*)?'
while [ $# -gt 0 ]; do
  case "$1" in
    --board|--frame-time|--box|--point)
      [ $# -ge 2 ] || die "$1 needs a value"
      case "$1" in
        --board) board=$2 ;;
        --frame-time) frame_time=$2 ;;
        --box) [[ $2 =~ ^$num,$num,$num,$num$ ]] || die "--box '$2' is not x,y,w,h"
          command="SELECT {t} ${2//,/ }" ;;
        --point) [[ $2 =~ ^$num,$num$ ]] || die "--point '$2' is not x,y"
          command="POINT {t} ${2//,/ }" ;;
      esac
      shift 2 ;;
    --cancel) command=CANCEL; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument $1" ;;
  esac
done
[[ $board =~ ^(.+):([0-9]+)$ ]] || { usage >&2; die "--board HOST:PORT is needed"; }
host=${BASH_REMATCH[1]} port=${BASH_REMATCH[2]}
[ -n "$command" ] || { usage >&2; die "one of --box, --point or --cancel is needed"; }
[[ $frame_time =~ ^[0-9]+$ ]] || die "--frame-time '$frame_time' is not a whole number of microseconds"
# bash's /dev/udp: one write, one datagram
printf 'MCVT1 %s\n' "${command/\{t\}/$frame_time}" > "/dev/udp/$host/$port"
