#!/usr/bin/env bash
# Build the Dockerfile with buildah (no Docker engine, no registry) and smoke-test it.
#  1. a Debian bookworm base (python3.11, venv) made locally with debootstrap;
#  2. `buildah bud --isolation chroot` of the Dockerfile on that base (pip reaches PyPI);
#  3. `buildah run`: start uvicorn as the image's user, wait for /readyz, check the web page
#     at / and its scripts, ask one worst case, run a two-case job on the image's Dask
#     cluster (its store in /home/advcoord/data).
# Needs root, buildah and debootstrap (apt-get install buildah debootstrap) and about
# 1.5 GB of disk: the base root filesystem (~0.25 GB in $ADVCOORD_BASE_CACHE) and buildah's
# vfs storage of the base and the image (~1.2 GB under /var/lib/containers).
#   scripts/check-image.sh          build and check (reuses the base when it is there)
#   scripts/check-image.sh --clean  remove what earlier runs left: the base cache, both
#                                   images and this script's working containers
set -euo pipefail
cd "$(dirname "$0")/.."
BASE=localhost/advcoord-base:bookworm
IMAGE=localhost/advcoord:latest
CACHE=${ADVCOORD_BASE_CACHE:-/var/tmp/advcoord-base-rootfs}
export BUILDAH_ISOLATION=chroot STORAGE_DRIVER=${STORAGE_DRIVER:-vfs}

usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }

prerequisites() {  # every missing one, with how to get it, before anything is written
  local missing=()
  [ "$(id -u)" = 0 ] || missing+=("root (run as root: debootstrap and chroot builds need it)")
  for tool in buildah debootstrap chroot; do
    command -v "$tool" >/dev/null 2>&1 || missing+=("$tool (apt-get install ${tool/chroot/coreutils})")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "check-image: missing prerequisites:" >&2
    printf '  - %s\n' "${missing[@]}" >&2
    exit 2
  fi
}

clean() {
  prerequisites
  buildah containers --format '{{.ContainerID}} {{.ImageName}}' 2>/dev/null \
    | awk -v a="$IMAGE" -v b="$BASE" '$2 == a || $2 == b {print $1}' | xargs -r buildah rm >/dev/null
  buildah rmi -f "$IMAGE" "$BASE" >/dev/null 2>&1 || true
  rm -rf "$CACHE"
  echo "check-image: removed $CACHE, $IMAGE and $BASE"
}

case "${1:-}" in
  -h|--help) usage; exit 0 ;;
  --clean) clean; exit 0 ;;
  "") ;;
  *) echo "check-image: unknown option $1 (try --help)" >&2; exit 2 ;;
esac
prerequisites

if ! buildah inspect --type image "$BASE" >/dev/null 2>&1; then
  if [ ! -x "$CACHE/usr/bin/python3" ]; then
    echo "== debootstrap bookworm into $CACHE"
    rm -rf "$CACHE"
    debootstrap --variant=minbase --include=python3,python3-venv,ca-certificates,passwd \
      bookworm "$CACHE" http://deb.debian.org/debian >/dev/null
    chroot "$CACHE" apt-get clean
  fi
  # A machine that reaches PyPI through an egress proxy with its own CA: give the base the
  # host's extra CAs (none on an ordinary network) so pip inside the build can verify it.
  if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
    cp /usr/local/share/ca-certificates/*.crt "$CACHE/usr/local/share/ca-certificates/"
    chroot "$CACHE" update-ca-certificates >/dev/null
  fi
  echo "== base image $BASE"
  ctr=$(buildah from scratch)
  mnt=$(buildah mount "$ctr")
  cp -a "$CACHE"/. "$mnt"/
  buildah umount "$ctr" >/dev/null
  buildah config --env PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin --cmd /bin/sh "$ctr"
  buildah commit --quiet "$ctr" "$BASE" >/dev/null
  buildah rm "$ctr" >/dev/null
fi

echo "== buildah bud $IMAGE"
start=$(date +%s)
buildah bud --quiet --isolation chroot --format docker --layers=false --build-arg BASE="$BASE" -t "$IMAGE" . >/dev/null
echo "built in $(( $(date +%s) - start )) s; $(buildah images --format '{{.Size}}' "$IMAGE")"
echo "user $(buildah inspect --type image --format '{{.Docker.Config.User}}' "$IMAGE"), healthcheck" \
  "$(buildah inspect --type image --format '{{.Docker.Config.Healthcheck.Test}}' "$IMAGE")"

echo "== smoke test (buildah run)"
ctr=$(buildah from "$IMAGE")
trap 'buildah rm "$ctr" >/dev/null 2>&1 || true' EXIT
buildah run --isolation chroot --user 10001 "$ctr" -- sh -c '
  uvicorn app.main:app --host 127.0.0.1 --port 8000 >/tmp/uvicorn.log 2>&1 &
  server=$!
  trap "kill \$server 2>/dev/null" EXIT
  python3 - <<PY
import json, sys, time, urllib.request
url = "http://127.0.0.1:8000"
for _ in range(120):
    try:
        if urllib.request.urlopen(url + "/readyz", timeout=2).status == 200:
            break
    except Exception:
        time.sleep(1)
else:
    print(open("/tmp/uvicorn.log").read()); sys.exit(1)
print("healthz:", urllib.request.urlopen(url + "/healthz").read().decode())
docs = urllib.request.urlopen(url + "/docs").read().decode()
assert "/static/api-docs/swagger-ui-bundle.js" in docs, "docs page does not use the packaged assets"
assert urllib.request.urlopen(url + "/static/api-docs/swagger-ui-bundle.js").status == 200
page = urllib.request.urlopen(url + "/")
assert "default-src" in page.headers["content-security-policy"], "the web page has no CSP"
html = page.read().decode()
assert "/static/web/js/main.js" in html, "the web page is not served at /"
for asset in ("/static/web/js/main.js", "/static/web/js/curves.js", "/static/web/style.css"):
    assert urllib.request.urlopen(url + asset).status == 200, asset
print("web page: / and its scripts served from the package")
req = urllib.request.Request(url + "/v1/worst-case", data=json.dumps(
    {"model": "SI", "alpha": "3/10", "gamma": "3/5"}).encode(), headers={"content-type": "application/json"})
body = json.load(urllib.request.urlopen(req))
print("worst-case SI 3/10 3/5:", body["efficiency"]["exact"], body["certificate"]["status"], "proven", body["proven"])
if body["efficiency"]["exact"] != "43/65" or not body["proven"]:
    sys.exit(1)
req = urllib.request.Request(url + "/v1/jobs", data=json.dumps(
    {"operation": "worst-case", "base": {"model": "SI", "alpha": "3/10"}, "grid": {"gamma": ["0", "3/5"]}}).encode(),
    headers={"content-type": "application/json"})
job = json.load(urllib.request.urlopen(req))
for _ in range(240):
    job = json.load(urllib.request.urlopen(url + "/v1/jobs/" + job["id"]))
    if job["state"] != "queued" and job["state"] != "running":
        break
    time.sleep(0.5)
rows = json.load(urllib.request.urlopen(url + "/v1/jobs/" + job["id"] + "/results"))["results"]
values = [r["result"]["efficiency"]["exact"] for r in rows]
print("job on Dask:", job["state"], values)
import os
print("job store:", [f for f in os.listdir("/home/advcoord/data") if f.endswith(".sqlite3")])
sys.exit(0 if job["state"] == "done" and values == ["1", "43/65"] else 1)
PY
'
echo "== image OK (scripts/check-image.sh --clean frees the disk)"
