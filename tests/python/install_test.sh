#!/bin/sh
# `cmake --install` puts the vmsim package where Debian's python3 finds it under the prefix: install
# into a temporary prefix and import it from there (not from the build tree).
#   install_test.sh BUILD_DIR PYTHON_INSTALL_DIR
set -eu
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$1" --prefix "$prefix" >/dev/null
cd "$prefix"
PYTHONPATH="$prefix/$2" /usr/bin/python3 -c "
import vmsim, sys
assert vmsim.__file__.startswith(sys.argv[1]), vmsim.__file__
assert 'plant' in vmsim.models()
from vmsim.env import SharedControlEnv
print('installed:', vmsim.__file__)
" "$prefix"
