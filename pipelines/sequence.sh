# Sourced by the pipeline scripts: reads a sequence in the OTB layout
# (img/ with JPEG frames numbered from any start, with any number of digits
# and an optional prefix: 0001.jpg, 000001.jpg, img00001.jpg; and
# groundtruth_rect.txt, whose first line is the initial box).
#
# mcvt_sequence SEQ_DIR sets seq_frames (the file names, in order),
# seq_pattern (multifilesrc's location), seq_start and seq_stop (its index
# and stop-index), seq_box (the first ground-truth line's numbers, an
# array) and seq_init_box ("x,y,w,h"); it calls die (the script's) on
# anything else.
mcvt_sequence() {
  local seq=$1 prefix digits last gt_line v
  [ -d "$seq" ] || die "$seq: no such folder"
  [ -d "$seq/img" ] || die "$seq: no img/ folder (expected the OTB layout: img/*.jpg and groundtruth_rect.txt)"
  [ -f "$seq/groundtruth_rect.txt" ] || die "$seq: no groundtruth_rect.txt"
  mapfile -t seq_frames < <(cd "$seq/img" && ls | grep -E '\.jpg$' | sort)
  [ ${#seq_frames[@]} -gt 0 ] || die "$seq/img: no .jpg frames"
  [[ ${seq_frames[0]} =~ ^(.*[^0-9])?([0-9]+)\.jpg$ ]] \
    || die "$seq/img/${seq_frames[0]}: no frame number before .jpg"
  prefix=${BASH_REMATCH[1]}
  digits=${BASH_REMATCH[2]}
  seq_start=$((10#$digits))
  seq_stop=$((seq_start + ${#seq_frames[@]} - 1))
  last=$(printf "%s%0${#digits}d.jpg" "$prefix" "$seq_stop")
  [ "${seq_frames[-1]}" = "$last" ] \
    || die "$seq/img: frames are not numbered ${seq_frames[0]}..$last without gaps (last is ${seq_frames[-1]})"
  seq_pattern="$seq/img/$prefix%0${#digits}d.jpg"

  read -r gt_line < "$seq/groundtruth_rect.txt" || die "$seq/groundtruth_rect.txt: empty"
  IFS=', 	' read -r -a seq_box <<< "${gt_line%$'\r'}"
  [ ${#seq_box[@]} -eq 4 ] || die "$seq/groundtruth_rect.txt:1: expected x,y,w,h, found '$gt_line'"
  for v in "${seq_box[@]}"; do
    [[ $v =~ ^-?[0-9]+(\.[0-9]*)?$ ]] || die "$seq/groundtruth_rect.txt:1: '$gt_line' is not a box (the target must be visible on the first frame)"
  done
  seq_init_box="${seq_box[0]},${seq_box[1]},${seq_box[2]},${seq_box[3]}"
}
