#!/usr/bin/env bash
# Provides what the test suite needs on a Debian-like machine (run as root; `make test` runs it):
# - PostgreSQL answering on 127.0.0.1:5432 for the role postgres without a password (the tests
#   create and drop their own databases): installed (apt-get install postgresql), a cluster
#   created if there is none, trust authentication for postgres from 127.0.0.1, started;
# - the redis-server binary (the distributed and fault tests start private servers on free
#   ports; no test touches another server) and a server on 127.0.0.1:6379 for `make serve`
#   with Celery: installed (apt-get install redis-server) and started when none answers;
# - Chromium at /usr/bin/chromium for the browser tests: installed (apt-get install chromium).
# What is already there is left alone. When something cannot be provided the script stops at
# once with one line naming it and how it tried (apt's output is in the file it names).
set -uo pipefail

PYTHON="${VENV:-.venv}/bin/python"
LOG=$(mktemp "${TMPDIR:-/tmp}/gearvib-ensure-test-services.XXXXXX")
UPDATED=""

fail() {
  echo "ensure-test-services: $*" >&2
  exit 1
}

apt_install() {
  [ "$(id -u)" = 0 ] || return 1
  command -v apt-get >/dev/null 2>&1 || return 1
  if [ -z "$UPDATED" ]; then
    apt-get update -qq >>"$LOG" 2>&1 || return 1
    UPDATED=1
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" \
    >>"$LOG" 2>&1
}

wait_until() {
  local tries=$1
  shift
  for _ in $(seq "$tries"); do
    "$@" && return 0
    sleep 0.2
  done
  return 1
}

postgres_answers() {
  "$PYTHON" - <<'EOF' >/dev/null 2>&1
import psycopg
psycopg.connect("host=127.0.0.1 port=5432 user=postgres dbname=postgres", connect_timeout=3).close()
EOF
}

ensure_postgres() {
  postgres_answers && return 0
  local tried="PostgreSQL on 127.0.0.1:5432 (role postgres, no password) is missing"
  if ! command -v pg_lsclusters >/dev/null 2>&1; then
    apt_install postgresql ||
      fail "$tried: apt-get install postgresql failed or needs root (log: $LOG)"
  fi
  if [ -z "$(pg_lsclusters -h 2>/dev/null)" ]; then
    local version
    version=$(ls /usr/lib/postgresql | sort -V | tail -n 1)
    pg_createcluster --port 5432 "$version" main >>"$LOG" 2>&1 ||
      fail "$tried: pg_createcluster $version main failed (log: $LOG)"
  fi
  local version name port
  read -r version name port _ < <(pg_lsclusters -h | sort -k3,3n | head -n 1)
  [ "$port" = 5432 ] || fail "$tried: the cluster $version/$name listens on port $port"
  local hba="/etc/postgresql/$version/$name/pg_hba.conf"
  if ! grep -q "gearvib tests" "$hba" 2>/dev/null; then
    sed -i '1i host all postgres 127.0.0.1/32 trust # gearvib tests' "$hba" 2>>"$LOG" ||
      fail "$tried: cannot add trust for postgres from 127.0.0.1 to $hba"
  fi
  pg_ctlcluster --skip-systemctl-redirect "$version" "$name" start >>"$LOG" 2>&1 ||
    pg_ctlcluster --skip-systemctl-redirect "$version" "$name" reload >>"$LOG" 2>&1
  wait_until 150 postgres_answers ||
    fail "$tried: started $version/$name with trust from 127.0.0.1, still refused (log: $LOG)"
}

ensure_redis() {
  if ! command -v redis-server >/dev/null 2>&1; then
    apt_install redis-server ||
      fail "redis-server is missing: apt-get install redis-server failed or needs root (log: $LOG)"
  fi
  redis_answers() { redis-cli -h 127.0.0.1 -p 6379 ping >/dev/null 2>&1; }
  redis_answers && return 0
  mkdir -p /var/lib/redis /var/log/redis
  redis-server --daemonize yes --bind 127.0.0.1 --port 6379 --save "" --appendonly no \
    --dir /var/lib/redis --logfile /var/log/redis/gearvib-tests.log >>"$LOG" 2>&1
  wait_until 50 redis_answers ||
    fail "Redis on 127.0.0.1:6379 is missing: redis-server --daemonize did not answer (log: $LOG)"
}

ensure_chromium() {
  [ -x /usr/bin/chromium ] && return 0
  local tried="Chromium (/usr/bin/chromium) is missing: apt-get install chromium"
  apt_install chromium || fail "$tried failed or needs root (log: $LOG)"
  [ -x /usr/bin/chromium ] || fail "$tried gave no /usr/bin/chromium (log: $LOG)"
}

[ -x "$PYTHON" ] || fail "the virtual environment ($PYTHON) is missing: run make (it installs it)"
ensure_postgres
ensure_redis
ensure_chromium
rm -f "$LOG"
