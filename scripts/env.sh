# Puts the built leme-cli and leme on PATH and the `leme` Python module on PYTHONPATH:
#   source scripts/env.sh              # build/release, the preset's build
#   source scripts/env.sh build/NAME   # another build directory
# Then `leme-cli ...`, `leme ...` and `/usr/bin/python3 -c "import leme"` work from anywhere
# (docs/python.md). LEME_CLI and LEME_SOURCE_DIR are set for the module's tests.
_leme_root="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")/.." && pwd)"
_leme_build="${1:-build/release}"
case "$_leme_build" in /*) ;; *) _leme_build="$_leme_root/$_leme_build" ;; esac
if [ ! -d "$_leme_build" ]; then
  echo "scripts/env.sh: no build directory $_leme_build (build first: scripts/run.sh)" >&2
else
  export PATH="$_leme_build/app:$_leme_build/app/gui:$PATH"
  export PYTHONPATH="$_leme_build/python${PYTHONPATH:+:$PYTHONPATH}"
  export LEME_CLI="$_leme_build/app/leme-cli"
  export LEME_SOURCE_DIR="$_leme_root"
  # leme-batch under mpirun (docs/batch.md): Open MPI refuses root (CI and containers run as
  # root) and a run with more ranks than detected slots unless told.
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_rmaps_base_oversubscribe=1
fi
unset _leme_root _leme_build
