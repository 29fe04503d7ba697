# ensure_packages PACKAGE...: sourced by setup.sh and tools/cross/arm64.sh,
# which define say and die.
#
# Installs those of the named Debian packages that are not installed yet.
# apt-get update runs only when something is missing.
apt_updated=0
ensure_packages() {
  local p missing=() unknown=() sudo=()
  for p in "$@"; do
    [ "$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)" = installed ] \
      || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0

  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null \
      || die "packages missing: ${missing[*]}; run as root, or install sudo"
    sudo=(sudo)
  fi
  say "installing ${missing[*]}"
  if [ $apt_updated -eq 0 ]; then
    "${sudo[@]}" apt-get update -q </dev/null || die "apt-get update failed"
    apt_updated=1
  fi
  for p in "${missing[@]}"; do
    # (Not piped into grep -q: with pipefail its early exit fails the pipe.)
    [[ $(apt-cache policy "$p" 2>/dev/null) == *"Candidate: "[!\(]* ]] || unknown+=("$p")
  done
  [ ${#unknown[@]} -eq 0 ] \
    || die "no installable package named ${unknown[*]} in this system's apt sources"
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -q --no-install-recommends "${missing[@]}" </dev/null \
    || die "apt-get install ${missing[*]} failed"
}
