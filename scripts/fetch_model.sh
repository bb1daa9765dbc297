#!/usr/bin/env bash
# Puts the Candide-3 model where the tools find it on a machine without
# ../shared/data: when neither ../shared/data/candide3.wfm nor
# data/candide3.wfm exists, downloads the public copy described in
# ../shared/data/CANDIDE3-SOURCE.md into data/ (ignored by git; never commit
# it) and keeps it only if its SHA-256 is the one given there. Stops within
# seconds, with one line saying where to get the file, when it cannot be
# downloaded. $CCA_CANDIDE_URL replaces the address (tests: file://...).
set -euo pipefail
cd "$(dirname "$0")/.."

model_sha256=1c45d6cb16856058bacfb5a67474f2263ee906290b42ed306c8957576da13aba
model_commit=d274b5c5c05420c5a4a2afe865f9c89bd9e7eb24
model_url=https://raw.githubusercontent.com/jorticus/face-replace/$model_commit/resources/mesh/candide3.wfm
url=${CCA_CANDIDE_URL:-$model_url}

[[ -f ../shared/data/candide3.wfm || -f data/candide3.wfm ]] && exit 0

from=""
[[ $url == "$model_url" ]] || from=" from $url"
where_to_get="get it from $model_url (or the Candide page, http://www.icg.isy.liu.se/candide/) and put it in data/candide3.wfm"
echo "setup: fetching the Candide-3 model (candide3.wfm) into data/" >&2
mkdir -p data
partial=data/.candide3.wfm.partial
trap 'rm -f "$partial"; rmdir data 2>/dev/null || true' EXIT

# One line on failure: the reason the downloader gave, then where to get the file.
if command -v curl >/dev/null; then
  reason=$(curl -fsS --connect-timeout 10 --max-time 60 -o "$partial" "$url" 2>&1) || rc=$?
else
  reason=$(python3 -c 'import sys, urllib.request
with urllib.request.urlopen(sys.argv[1], timeout=10) as r, open(sys.argv[2], "wb") as f: f.write(r.read())' \
    "$url" "$partial" 2>&1 | tail -n 1) || rc=$?
fi
if [[ ${rc:-0} -ne 0 || ! -s $partial ]]; then
  echo "setup: error: could not download candide3.wfm$from${reason:+ (${reason//$'\n'/ })}; $where_to_get" >&2
  exit 1
fi
if [[ $(sha256sum "$partial" | cut -d' ' -f1) != "$model_sha256" ]]; then
  echo "setup: error: the downloaded candide3.wfm$from does not have SHA-256 $model_sha256 (not kept); $where_to_get" >&2
  exit 1
fi
mv "$partial" data/candide3.wfm
trap - EXIT
echo "setup: data/candide3.wfm: SHA-256 checked" >&2
