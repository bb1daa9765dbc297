# Shared by the scripts in scripts/ (sourced, never run).

# install_missing WHO PACKAGE...: apt-get installs the Debian packages that are
# not installed yet (with sudo unless root), saying so as WHO.
install_missing() {
  local who=$1 p
  shift
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "$who: installing ${missing[*]}" >&2
  local sudo=""
  [[ $(id -u) -eq 0 ]] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# parse_build_and_ctest_args ARG...: -h/--help (calls usage and exits),
# --build-only (sets build_only=1); everything else goes to ctest_args.
parse_build_and_ctest_args() {
  build_only=0
  ctest_args=()
  local arg
  for arg in "$@"; do
    case "$arg" in
      -h|--help) usage; exit 0 ;;
      --build-only) build_only=1 ;;
      *) ctest_args+=("$arg") ;;
    esac
  done
}
