# Sourced by the client test scripts: `install_pins NAME==VERSION …` installs each package from PyPI
# unless that exact version is already installed.
install_pins() {
  local pin name version
  for pin in "$@"; do
    name=${pin%%==*} version=${pin##*==}
    if ! python3 -c "import importlib.metadata as m, sys; sys.exit(m.version('$name') != '$version')" 2>/dev/null; then
      python3 -m pip install --quiet --disable-pip-version-check "$pin"
    fi
  done
}
