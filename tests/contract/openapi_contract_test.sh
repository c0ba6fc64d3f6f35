#!/usr/bin/env bash
# End-to-end contract test: starts the real `sketchlift serve` on a free loopback port,
# sends real requests, and checks every response against openapi.yaml.
# Usage: openapi_contract_test.sh SKETCHLIFT_BINARY SOURCE_DIR
set -euo pipefail
bin="$1"; src="$2"
work="$(mktemp -d)"
trap 'kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; rm -rf "$work"' EXIT

port=$(node -e 'const s=require("net").createServer().listen(0,"127.0.0.1",()=>{console.log(s.address().port);s.close()})')
"$bin" serve --experimental --host 127.0.0.1 --port "$port" --openapi "$src/openapi.yaml" 2>"$work/server.log" &
pid=$!
for _ in $(seq 1 100); do
  curl -fsS "http://127.0.0.1:$port/livez" >/dev/null 2>&1 && break
  sleep 0.1
done

cases="$work/cases.json"
echo "[" > "$cases"
first=1
# request METHOD PATH STATUS [curl args...]: sends, asserts the status, records the case.
request() {
  local method="$1" path="$2" want="$3"; shift 3
  local n; n=$(ls "$work" | grep -c '^body' || true)
  local body="$work/body$n" headers="$work/headers$n"
  local got
  got=$(curl -sS -o "$body" -D "$headers" -w '%{http_code}' -X "$method" "http://127.0.0.1:$port$path" "$@")
  if [[ "$got" != "$want" ]]; then
    echo "FAIL $method $path: status $got, expected $want"; cat "$body"; echo; exit 1
  fi
  grep -qi '^x-request-id:' "$headers" || { echo "FAIL $method $path: no X-Request-Id"; exit 1; }
  local ctype; ctype=$(grep -i '^content-type:' "$headers" | head -1 | cut -d' ' -f2- | tr -d '\r')
  local route="${path%%\?*}"
  [[ $first == 1 ]] || echo "," >> "$cases"
  first=0
  printf '{"path":"%s","method":"%s","status":%s,"content_type":"%s","body_file":"%s"}\n' \
    "$route" "${method,,}" "$want" "$ctype" "$body" >> "$cases"
}

square='{"curves":[{"id":"a","points":[[0,0,0],[1,0,0]]},{"id":"b","points":[[1,0,0],[1,1,0]]},
 {"id":"c","points":[[1,1,0],[0,1,0]]},{"id":"d","points":[[0,1,0],[0,0,0]]}],
 "cycles":[["a","b","c","d"]],"options":{"edge_length":0.25}}'
json=(-H 'Content-Type: application/json')

request GET /livez 200
request GET /readyz 200
request GET /metrics 200
request GET /openapi.yaml 200
request POST /v1/quadrangulate 200 "${json[@]}" --data "$square"
# Two given cycles along y = 0 on curves they do not share: a non-empty t_junctions list.
request POST /v1/quadrangulate 200 "${json[@]}" --data '{"curves":[
 {"id":"a","points":[[0,0,0],[1,0,0]]},{"id":"b","points":[[1,0,0],[1,1,0]]},
 {"id":"c","points":[[1,1,0],[0,1,0]]},{"id":"d","points":[[0,1,0],[0,0,0]]},
 {"id":"e","points":[[0,-1,0],[1.25,-1,0]]},{"id":"f","points":[[1.25,-1,0],[1.25,0,0]]},
 {"id":"g","points":[[1.25,0,0],[0,0,0]]},{"id":"h","points":[[0,0,0],[0,-1,0]]}],
 "cycles":[["a","b","c","d"],["e","f","g","h"]],"options":{"edge_length":0.1}}'
request POST '/v1/quadrangulate?format=obj' 200 "${json[@]}" --data "$square"
request POST '/v1/quadrangulate?format=glb' 200 "${json[@]}" --data "$square"
request POST /v1/quadrangulate 400 "${json[@]}" --data '{"curves": ['
request POST /v1/quadrangulate 422 "${json[@]}" --data '{"curves": "nope"}'
request POST /v1/quadrangulate 422 "${json[@]}" \
  --data '{"curves":[{"id":"a","points":[[0,0,0],[1,0,0]]}],"cycles":[["a","c9"]]}'
request POST /v1/quadrangulate 415 -H 'Content-Type: image/png' --data 'x'

# pose-from-gesture: a ground-truth drawing of a shared rig, as multipart and as JSON.
rig="$src/tests/data/rigs/RiggedFigure.glb"
"$bin" render-contours "$rig" --view 90,5,0 --height 600 -o "$work/figure.svg" 2>/dev/null
node -e 'const fs=require("fs");fs.writeFileSync(process.argv[3],JSON.stringify({rig:{glb_base64:fs.readFileSync(process.argv[1]).toString("base64")},drawing:{svg:fs.readFileSync(process.argv[2],"utf8")},options:{candidates:2}}))' \
  "$rig" "$work/figure.svg" "$work/pose.json"
request POST /v1/pose-from-gesture 200 -F "rig=@$rig" -F "drawing=@$work/figure.svg"
request POST '/v1/pose-from-gesture?diagnostics=svg' 200 "${json[@]}" --data-binary "@$work/pose.json"
request POST '/v1/pose-from-gesture?format=glb' 200 -F "rig=@$rig" -F "drawing=@$work/figure.svg"
request POST /v1/pose-from-gesture 422 "${json[@]}" --data '{"rig":{"glb_base64":""},"drawing":{"svg":"<svg/>"},"extra":1}'
request POST /v1/pose-from-gesture 400 "${json[@]}" --data '{"rig": '
request POST /v1/pose-from-gesture 415 -H 'Content-Type: image/png' --data 'x'
arm='{"drawing":{"strokes":[[[25,100],[40,85],[200,85],[215,100],[200,115],[40,115],[25,100]]]},
 "skeleton":{"joints":[{"name":"shoulder","parent":null,"position":[40,100,50]},
 {"name":"elbow","parent":"shoulder","position":[120,100,50]},{"name":"hand","parent":"elbow","position":[200,100,50]}]},
 "options":{"ring_vertices":12}}'
request POST /v1/build-canvas 200 "${json[@]}" --data "$arm"
request POST '/v1/build-canvas?diagnostics=svg' 200 "${json[@]}" --data "$arm"
request POST '/v1/build-canvas?format=glb' 200 "${json[@]}" --data "$arm"
request POST /v1/build-canvas 422 "${json[@]}" --data '{"drawing":{"strokes":[]},"skeleton":{"joints":[]}}'
request POST /v1/build-canvas 400 "${json[@]}" --data '{"drawing":'
request POST /v1/build-canvas 415 -H 'Content-Type: image/png' --data 'x'
echo "]" >> "$cases"

node "$src/tools/check-openapi-response.mjs" "$src/openapi.yaml" "$cases"
curl -fsS "http://127.0.0.1:$port/livez" >/dev/null
echo "contract: all responses match openapi.yaml"
