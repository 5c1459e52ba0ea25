#!/usr/bin/env bash
# Set up a virtual environment in .venv (once), install the package with its
# test extras, and run the test suite.
#
#   bash tools/test.sh                 # the full suite: every test but the opt-in ones (what .ci/run runs),
#                                      # one pytest-xdist worker per core (-n auto --dist loadfile: a file's
#                                      # tests stay in one process); add -n 0 for one process (--pdb)
#   bash tools/test.sh --quick         # the same without the tests marked slow (-m "not slow"), for the
#                                      # edit-test loop
#   bash tools/test.sh [--quick] ARGS  # other arguments go to pytest (tests/test_x.py -k name, -x, ...)
#
# The opt-in tests are never run by default: `realtime` (wall-clock assertions; add --realtime or
# PYJSB_REALTIME=1 on a quiet machine) and `flightgear` (a real fgfs; -m flightgear). A test of 5 s or
# more is marked `slow`; PYJSB_CHECK_SLOW=1 fails any unmarked test whose call takes 5 s or more
# (opt-in: run it on a quiet machine; tests/conftest.py).
#
# The package is (re)installed into .venv when pyproject.toml changed since the last install
# (its sha256 is kept in .venv/.pyjsb-installed; the install is editable, so source edits need none);
# PYJSB_REINSTALL=1 forces it.
#
# The instructor page's browser test (tests/test_instructor.py) needs Debian's
# headless Chromium (/usr/bin/chromium): it is installed with apt-get when
# missing and apt-get is there and we are root (CI on a fresh machine). Without
# it the test skips with the reason. PYJSB_NO_APT=1 skips the install.
set -euo pipefail
cd "$(dirname "$0")/.."
args=()
workers=(-n auto --dist loadfile)   # unless the arguments choose (-n N, -n0, --numprocesses, -p no:xdist)
for a in "$@"; do
    case "$a" in
        --quick) args+=(-m "not slow") ;;
        -n|-n[0-9]*|--numprocesses*|--dist*|no:xdist) workers=(); args+=("$a") ;;
        *) args+=("$a") ;;
    esac
done
args=(${workers[@]+"${workers[@]}"} ${args[@]+"${args[@]}"})
if [ -z "${PYJSB_NO_APT:-}" ] && ! command -v chromium >/dev/null 2>&1 && [ ! -x /usr/bin/chromium ]; then
    if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
        echo "tools/test.sh: installing Debian's chromium for the instructor page's browser test" >&2
        if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
                   chromium >/dev/null; }; then
            echo "tools/test.sh: could not install chromium; the browser test will skip" >&2
        fi
    else
        echo "tools/test.sh: chromium is missing and apt-get (as root) is not available; the browser test will skip" >&2
    fi
fi
# The real-FlightGear tests (-m flightgear: tests/test_fg_aircraft.py, test_fly_flightgear.py,
# test_flightgear.py) need Debian's FlightGear 2020.3 (/usr/games/fgfs, about 1.9 GB), xvfb-run and
# dbus-run-session: installed like chromium, only when those tests are asked for. Without them the
# tests skip, saying which is missing.
wants_fg=""
for a in "$@"; do case "$a" in *flightgear*) wants_fg=1 ;; esac; done
if [ -n "$wants_fg" ] && [ -z "${PYJSB_NO_APT:-}" ] \
        && { [ ! -x /usr/games/fgfs ] || ! command -v xvfb-run >/dev/null 2>&1 \
             || ! command -v dbus-run-session >/dev/null 2>&1; }; then
    if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
        echo "tools/test.sh: installing Debian's flightgear, xvfb and dbus for the real-FlightGear tests" >&2
        if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
                   flightgear xvfb dbus >/dev/null; }; then
            echo "tools/test.sh: could not install flightgear; the real-FlightGear tests will skip" >&2
        fi
    else
        echo "tools/test.sh: flightgear/xvfb/dbus are missing and apt-get (as root) is not available; the real-FlightGear tests will skip" >&2
    fi
fi
if [ ! -x .venv/bin/python ]; then python3 -m venv .venv; fi
# Bytecode is cached even when the environment says PYTHONDONTWRITEBYTECODE (some sandboxes do): without
# it every pytest-xdist worker re-compiles pytest's assertion rewrite of every test module (~10 s of CPU
# per worker) and every `python -m pyjsb_highalpha` a test starts re-compiles the package. The cache goes
# under .venv (PYTHONPYCACHEPREFIX), so that the checkout gets no __pycache__ folders from it.
if [ -n "${PYTHONDONTWRITEBYTECODE:-}" ]; then
    unset PYTHONDONTWRITEBYTECODE
    export PYTHONPYCACHEPREFIX="${PYTHONPYCACHEPREFIX:-$PWD/.venv/pycache}"
fi
stamp=.venv/.pyjsb-installed
want="$(sha256sum pyproject.toml | cut -d' ' -f1)"
if [ -n "${PYJSB_REINSTALL:-}" ] || [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    .venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test]'
    echo "$want" > "$stamp"
fi
exec .venv/bin/python -m pytest -q -p no:cacheprovider ${args[@]+"${args[@]}"}
