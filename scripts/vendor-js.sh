#!/usr/bin/env bash
# The operator page's graph library, as the package ships it: cytoscape 3.35.0 from the npm
# registry (its built dist/cytoscape.min.js and its licence), pinned by version and by the
# integrity the registry publishes for that tarball. Run it to check the shipped files or to
# put them back; a new version is a change of VERSION and INTEGRITY here, and of
# LIBRARY_STYLE in semmem/service/static.py (the hash of the one style sheet it adds).
set -euo pipefail
cd "$(dirname "$0")/.."
VERSION=3.35.0
INTEGRITY="sha512-sMvBIXiGMnhkCaWz2R06FwF/27MNlS+Tqvi17foO9UhnUg3XGZccKjxsvEqQFAQYMSSZmN5SxYzUYlQ0DOJJ3g=="
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent "cytoscape@$VERSION" >/dev/null)
tarball="$work/cytoscape-$VERSION.tgz"
got="sha512-$(openssl dgst -sha512 -binary "$tarball" | base64 -w0)"
if [ "$got" != "$INTEGRITY" ]; then
    echo "vendor-js: cytoscape $VERSION's tarball has integrity $got, expected $INTEGRITY" >&2
    exit 1
fi
tar -xzf "$tarball" -C "$work" package/dist/cytoscape.min.js package/LICENSE
target=semmem/service/page/vendor
mkdir -p "$target"
cp "$work/package/dist/cytoscape.min.js" "$target/cytoscape.min.js"
cp "$work/package/LICENSE" "$target/cytoscape.LICENSE.txt"
echo "vendor-js: cytoscape $VERSION in $target (integrity checked)"
