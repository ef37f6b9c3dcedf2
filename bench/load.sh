#!/usr/bin/env bash
# Bounded load test of the HTTP service on 127.0.0.1 with `hey` (apt-get install hey).
# Cached: one worst-case query repeated (served from the LRU after the first answer).
# Uncached: the same query with ADVCOORD_CACHE_SIZE=0, so every request goes to a worker;
# concurrency equals the number of workers (more would be refused with 503 by design).
# Prints a markdown table: requests, concurrency, throughput, p50, p99, non-2xx count.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
PORT=${PORT:-8765}
N_CACHED=${N_CACHED:-5000}
N_UNCACHED=${N_UNCACHED:-1000}
WORKERS=${ADVCOORD_WORKERS:-2}
BODY='{"model":"SI","alpha":"3/10","gamma":"3/5"}'

serve() {  # serve CACHE_SIZE
  ADVCOORD_CACHE_SIZE=$1 ADVCOORD_WORKERS=$WORKERS .venv/bin/uvicorn app.main:app --host 127.0.0.1 \
    --port "$PORT" --log-level warning &
  SERVER=$!
  for _ in $(seq 120); do
    curl -sf "http://127.0.0.1:$PORT/readyz" >/dev/null && return 0
    sleep 0.5
  done
  echo "server did not become ready" >&2; exit 1
}

row() {  # row LABEL N C
  out=$(hey -n "$2" -c "$3" -m POST -T application/json -d "$BODY" "http://127.0.0.1:$PORT/v1/worst-case")
  rps=$(awk '/Requests\/sec/ {print $2}' <<<"$out")
  p50=$(awk '/ 50% in/ {print $3}' <<<"$out")
  p99=$(awk '/ 99% in/ {print $3}' <<<"$out")
  ok=$(awk '/\[200\]/ {print $2}' <<<"$out")
  printf '| %s | %s | %s | %.0f | %.1f | %.1f | %s |\n' "$1" "$2" "$3" "$rps" "$(bc -l <<<"$p50*1000")" \
    "$(bc -l <<<"$p99*1000")" "$(( $2 - ${ok:-0} ))"
}

echo "# $(uname -m), $(nproc) cores, $WORKERS solver workers, one uvicorn process"
echo "| queries | requests | concurrency | req/s | p50 ms | p99 ms | errors |"
echo "|---|---:|---:|---:|---:|---:|---:|"
serve 4096
curl -sf -X POST -H 'content-type: application/json' -d "$BODY" "http://127.0.0.1:$PORT/v1/worst-case" >/dev/null
row "cached worst-case" "$N_CACHED" 20
kill "$SERVER"; wait "$SERVER" 2>/dev/null || true
serve 0
row "uncached worst-case (MILP)" "$N_UNCACHED" "$WORKERS"
kill "$SERVER"; wait "$SERVER" 2>/dev/null || true
