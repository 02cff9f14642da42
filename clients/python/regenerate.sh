#!/usr/bin/env bash
# Regenerates the generated part of the Python client package, clients/python/uavplan_client/, from
# openapi/openapi.json with the pinned openapi-python-client (generator-requirements.txt), the
# configuration openapi-python-client.yaml and the template in templates/ (the package's __init__,
# which also re-exports the hand-written easy.py). Any generator warning fails the run. easy.py and
# py.typed (the package is typed, PEP 561) are hand-written: kept, and left out of the check.
#
#   bash clients/python/regenerate.sh           # rewrite the generated files (easy.py is kept)
#   bash clients/python/regenerate.sh --check   # change nothing; fail with the diff when the
#                                               # committed files are not what the spec generates
#
# Both generate into a scratch directory under target/ with the generator in a virtualenv there.
set -euo pipefail
cd "$(dirname "$0")/../.."

check=0
case "${1:-}" in
  "") ;;
  --check) check=1 ;;
  *) echo "usage: $0 [--check]" >&2; exit 2 ;;
esac

PKG=clients/python/uavplan_client
HAND_WRITTEN=(easy.py py.typed) # files of $PKG that the generator does not write
WORK=target/clients-python
VENV=$WORK/generator-venv
REQS=clients/python/generator-requirements.txt

mkdir -p "$WORK"
[[ -x "$VENV/bin/python" ]] || python3 -m venv "$VENV"
if ! diff -q <(grep -v '^#' "$REQS" | sort -f) <("$VENV/bin/python" -m pip freeze --all --exclude pip --exclude setuptools --exclude wheel | sort -f) >/dev/null; then
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r "$REQS"
fi
export PATH="$PWD/$VENV/bin:$PATH" # the post hooks run the pinned ruff from PATH

out=$WORK/generated
rm -rf "$out"
mkdir -p "$out"
openapi-python-client generate --path openapi/openapi.json --meta none --overwrite \
  --config clients/python/openapi-python-client.yaml \
  --custom-template-path clients/python/templates \
  --output-path "$out/uavplan_client" --fail-on-warning >"$out/generator.log" 2>&1 ||
  { cat "$out/generator.log" >&2; echo "openapi-python-client failed (warnings fail too)" >&2; exit 1; }
if grep -qi 'warning' "$out/generator.log"; then
  cat "$out/generator.log" >&2
  echo "openapi-python-client printed a warning" >&2
  exit 1
fi

excludes=(--exclude=__pycache__)
for f in "${HAND_WRITTEN[@]}"; do excludes+=("--exclude=$f"); done
if [[ $check -eq 1 ]]; then
  if ! diff -ru "${excludes[@]}" "$out/uavplan_client" "$PKG"; then
    echo "$PKG is not what openapi/openapi.json generates: run bash clients/python/regenerate.sh and commit" >&2
    exit 1
  fi
  echo "$PKG matches openapi/openapi.json"
  exit 0
fi

mkdir -p "$PKG"
keep=()
for f in "${HAND_WRITTEN[@]}"; do keep+=(! -path "$PKG/$f"); done
find "$PKG" -mindepth 1 -type f "${keep[@]}" -delete
find "$PKG" -mindepth 1 -type d -empty -delete
cp -R "$out/uavplan_client/." "$PKG/"
echo "regenerated $PKG from openapi/openapi.json"
