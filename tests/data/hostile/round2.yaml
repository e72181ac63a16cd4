# The second held-out round of hostile cases (issue 29): written, with the outcome each must
# have, before any of them was run. tests/test_held_out_round2.py runs them (marker slow) on a
# copy of a memory made for the round (the experiment-1 table, two instructions in its history).
#
# A case: id, kind (output | query | cloud | image | environment), what it tries (note), the
# set-up in its own folder (the memory is m.sqlite3 and m.owl there), the command (semmem's
# arguments; {tmp} is the case's folder, {port} a local HTTP listener that counts requests),
# and what must hold: the exit status (one or a list), words the output must say, the memory
# unchanged, what paths must be afterwards, the seconds it may take, no request fetched.
# Every case must also print no traceback and no "internal error".

- id: out-dotdot-to-memory
  kind: output
  note: the memory named through a folder and ..
  setup: [{mkdir: sub}]
  run: [export, --memory, m.sqlite3, -o, sub/../m.sqlite3]
  exit: 2
  says: [memory file]
  unchanged: true
- id: out-symlink-chain-to-memory
  kind: output
  note: a link to a link to the memory file
  setup: [{symlink: [b.ttl, m.sqlite3]}, {symlink: [a.ttl, b.ttl]}]
  run: [export, --memory, m.sqlite3, -o, a.ttl]
  exit: 2
  unchanged: true
  paths: {a.ttl: symlink, b.ttl: symlink}
- id: out-absolute-link-to-ontology
  kind: output
  note: an absolute symbolic link to the memory's ontology file, RDF/XML of the prior
  setup: [{symlink: [onto-link.owl, "{tmp}/m.owl"]}]
  run: [export, --memory, m.sqlite3, --graph, prior, --format, xml, -o, onto-link.owl]
  exit: 2
  says: [ontology file]
  unchanged: true
- id: out-hardlink-to-lock
  kind: output
  note: a hard link of the memory's lock file
  setup: [{touch: m.sqlite3.lock}, {hardlink: [h.ttl, m.sqlite3.lock]}]
  run: [export, --memory, m.sqlite3, -o, h.ttl]
  exit: 2
  says: [lock]
  unchanged: true
- id: out-history-to-shm
  kind: output
  note: the history export over the write-ahead log index, through ./
  run: [export, --memory, m.sqlite3, --graph, history, -o, ./m.sqlite3-shm]
  exit: 2
  unchanged: true
- id: out-show-through-link-to-memory
  kind: output
  note: the picture through a link to the memory file
  setup: [{symlink: [pic.svg, m.sqlite3]}]
  run: [show, --memory, m.sqlite3, -o, pic.svg]
  exit: 2
  unchanged: true
  paths: {pic.svg: symlink}
- id: out-teach-save-over-ontology
  kind: output
  note: a demonstration saved over the memory's ontology file, refused before learning
  run: [teach, Nut, --task, pick, --demonstration, "{root}/tests/data/fuzz/demonstration/valid.json", --memory, m.sqlite3, --save, m.owl]
  exit: 2
  unchanged: true
- id: out-perceive-to-own-char-device
  kind: output
  note: a character device node (/dev/null's numbers) made in the case's folder, as -o
  setup: [{chardev: [mynull, 1, 3]}]
  run: [perceive, --scene, "{root}/tests/data/scenes/experiment1.yaml", -o, mynull]
  exit: 0
  paths: {mynull: chardev}
  seconds: 120
- id: out-perceive-through-link-to-file
  kind: output
  note: -o a symbolic link to a file; the link stays, the file gets the scene
  setup: [{write: [real.yaml, "old\n"]}, {symlink: [link.yaml, real.yaml]}]
  run: [perceive, --scene, "{root}/tests/data/scenes/experiment1.yaml", -o, link.yaml]
  exit: 0
  paths: {link.yaml: symlink, real.yaml: file}
  file_says: {real.yaml: objects}
  seconds: 120
- id: out-fifo-nobody-reads
  kind: output
  note: a FIFO with no reader as -o
  setup: [{fifo: out.fifo}]
  run: [export, --memory, m.sqlite3, -o, out.fifo]
  exit: 2
  says: [FIFO]
  unchanged: true
  paths: {out.fifo: fifo}
  seconds: 20
- id: out-dev-fd-1
  kind: output
  note: standard output named by its descriptor
  run: [export, --memory, m.sqlite3, -o, /dev/fd/1]
  exit: 0
  says: ["@prefix"]
- id: out-dangling-link-into-dev
  kind: output
  note: a broken link whose target would be a new file in /dev
  setup: [{symlink: [new.ttl, /dev/semmem-heldout-new]}]
  run: [export, --memory, m.sqlite3, -o, new.ttl]
  exit: 2
  paths: {/dev/semmem-heldout-new: absent}
- id: out-parent-is-a-file
  kind: output
  note: a path whose folder is the memory file
  run: [export, --memory, m.sqlite3, -o, m.sqlite3/x.ttl]
  exit: 2
  unchanged: true
- id: out-empty-name
  kind: output
  note: an empty -o
  run: [export, --memory, m.sqlite3, -o, ""]
  exit: 2
  unchanged: true
- id: out-api-export-over-memory
  kind: output
  note: the library's export(path=) given the memory file itself
  python: |
    import semmem, sys
    from semmem.errors import BadInputError
    with semmem.Memory.open("m.sqlite3") as memory:
        try:
            memory.export("all", "nt", "m.sqlite3")
        except BadInputError as exc:
            print("refused:", exc)
            sys.exit(2)
  exit: 2
  says: [refused]
  unchanged: true
- id: out-url-file-over-memory
  kind: output
  note: the service's URL file given as the memory file
  run: [serve, --memory, m.sqlite3, --port, "0", --url-file, m.sqlite3]
  exit: 2
  unchanged: true
  seconds: 30
- id: q-service-lower-case
  kind: query
  note: SERVICE written in lower case, to a listener here
  query: "select * where { service <http://127.0.0.1:{port}/sparql> { ?s ?p ?o } }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  says: [SERVICE]
  fetched: 0
- id: q-service-silent-nested
  kind: query
  note: SERVICE SILENT inside OPTIONAL inside UNION
  query: "SELECT * WHERE { { ?a ?b ?c } UNION { OPTIONAL { SERVICE SILENT <http://127.0.0.1:{port}/q> { ?s ?p ?o } } } }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  fetched: 0
- id: q-service-variable
  kind: query
  note: SERVICE on a variable bound to the listener's address
  query: "SELECT * WHERE { VALUES ?svc { <http://127.0.0.1:{port}/q> } SERVICE ?svc { ?s ?p ?o } }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  fetched: 0
- id: q-from-named-remote
  kind: query
  note: FROM NAMED a graph at the listener's address
  query: "SELECT * FROM NAMED <http://127.0.0.1:{port}/g> WHERE { GRAPH ?g { ?s ?p ?o } }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  fetched: 0
- id: q-describe-remote-iri
  kind: query
  note: "DESCRIBE an IRI of the listener (describes what the history holds of it: nothing)"
  query: "DESCRIBE <http://127.0.0.1:{port}/x>"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 0
  fetched: 0
- id: q-insert-where
  kind: query
  note: an update where a query is expected
  query: "INSERT { ?s ?p ?o } WHERE { ?s ?p ?o }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  says: [update]
  unchanged: true
- id: q-load-into
  kind: query
  note: LOAD from the listener into a graph
  query: "LOAD <http://127.0.0.1:{port}/x> INTO GRAPH <urn:g>"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  fetched: 0
  unchanged: true
- id: q-negated-path-star
  kind: query
  note: a negated property set under a star, counted
  query: "SELECT (COUNT(*) AS ?n) WHERE { ?a (!<urn:nothing>)* ?b }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq, --time-limit, "2"]
  exit: [0, 2]
  seconds: 6
- id: q-seven-way-join-ordered
  kind: query
  note: a seven-way cross join, ordered, under a 1.5 s limit
  query: "SELECT * WHERE { ?a ?b ?c . ?d ?e ?f . ?g ?h ?i . ?j ?k ?l . ?m ?n ?o . ?p ?q ?r . ?s ?t ?u } ORDER BY ?a ?u"
  run: [history, --memory, m.sqlite3, --sparql, q.rq, --time-limit, "1.5"]
  exit: 2
  says: [1.5 s]
  seconds: 6
- id: q-max-rows
  kind: query
  note: every triple, at most 3 rows
  query: "SELECT * WHERE { ?s ?p ?o }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq, --max-rows, "3"]
  exit: 2
  says: ["3"]
- id: q-deeply-nested
  kind: query
  note: 500 nested groups
  query_gen: nested_groups:500
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  seconds: 15
- id: q-too-long
  kind: query
  note: a query of 100,000 characters
  query_gen: long_query:100000
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  says: [characters]
- id: q-utf16-bytes
  kind: query
  note: a query file in UTF-16 with its byte order mark
  query_gen: utf16_query
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  says: [UTF-16]
- id: q-fifo-nobody-writes
  kind: query
  note: --sparql a FIFO with no writer
  setup: [{fifo: q.fifo}]
  run: [history, --memory, m.sqlite3, --sparql, q.fifo]
  exit: 2
  says: [FIFO]
  seconds: 20
- id: q-zero-time-limit
  kind: query
  note: a time limit of 0 s
  query: "SELECT * WHERE { ?s ?p ?o } LIMIT 1"
  run: [history, --memory, m.sqlite3, --sparql, q.rq, --time-limit, "0"]
  exit: 2
- id: c-pcd-binary-truncated
  kind: cloud
  note: 1,000 binary points claimed, 100 bytes given
  file: [c.pcd, pcd_binary_short]
  run: [perceive, c.pcd]
  exit: 2
  seconds: 5
- id: c-pcd-compressed-lie
  kind: cloud
  note: binary_compressed with an uncompressed size that is not points x point size
  file: [c.pcd, pcd_compressed_lie]
  run: [perceive, c.pcd]
  exit: 2
  seconds: 5
- id: c-pcd-grid-mismatch
  kind: cloud
  note: WIDTH 100, HEIGHT 100, POINTS 5
  file: [c.pcd, pcd_grid_mismatch]
  run: [perceive, c.pcd]
  exit: 2
  says: [WIDTH]
  seconds: 5
- id: c-ply-big-endian-short
  kind: cloud
  note: binary big-endian PLY claiming 100,000 vertices, 10 bytes given
  file: [c.ply, ply_big_endian_short]
  run: [perceive, c.ply]
  exit: 2
  seconds: 5
- id: c-ply-face-claim
  kind: cloud
  note: 3 vertices and 2,000,000,000 faces of a list property
  file: [c.ply, ply_face_claim]
  run: [perceive, c.ply]
  exit: 2
  seconds: 5
- id: c-pts-count-claim
  kind: cloud
  note: a .pts whose first line claims 99,999,999,999 points
  file: [c.pts, pts_count_claim]
  run: [perceive, c.pts]
  exit: 2
  seconds: 5
- id: c-xyz-letters
  kind: cloud
  note: an .xyz file of words
  file: [c.xyz, xyz_words]
  run: [perceive, c.xyz]
  exit: 2
  seconds: 30
- id: c-folder-named-pcd
  kind: cloud
  note: a folder named like a cloud
  setup: [{mkdir: d.pcd}]
  run: [perceive, d.pcd]
  exit: 2
  seconds: 5
- id: c-symlink-loop
  kind: cloud
  note: a cloud path that is a loop of links
  setup: [{symlink: [loop.pcd, loop2.pcd]}, {symlink: [loop2.pcd, loop.pcd]}]
  run: [perceive, loop.pcd]
  exit: 2
  seconds: 5
- id: c-convert-huge-ply
  kind: cloud
  note: perception convert on an ASCII PLY claiming 4,000,000,000 vertices
  file: [h.ply, ply_ascii_huge]
  run: [perception, convert, h.ply, -o, out]
  exit: 2
  paths: {out.json: absent}
  seconds: 5
- id: i-png-bomb-claim
  kind: image
  note: a depth PNG whose header claims 60,000 x 60,000 pixels
  frame: [f, {depth: png_claim_60000}]
  run: [perceive, f.json]
  exit: 2
  says: [pixels]
  seconds: 5
- id: i-png-cut-after-header
  kind: image
  note: a depth PNG cut after its header chunk
  frame: [f, {depth: png_cut}]
  run: [perceive, f.json]
  exit: 2
  seconds: 5
- id: i-jpeg-without-frame
  kind: image
  note: the colour image is JPEG bytes with no frame header
  frame: [f, {depth: png_depth_ok, color: jpeg_no_sof}]
  run: [perceive, f.json]
  exit: 2
  seconds: 5
- id: i-depth-8-bit
  kind: image
  note: an 8-bit grey image as the depth image
  frame: [f, {depth: png_gray8}]
  run: [perceive, f.json]
  exit: 2
  says: [16-bit]
  seconds: 5
- id: i-size-not-the-json
  kind: image
  note: a 4 x 3 depth image for a frame the JSON says is 640 x 480
  frame: [f, {depth: png_depth_4x3, json_size: [640, 480]}]
  run: [perceive, f.json]
  exit: 2
  says: [pixels]
  seconds: 5
- id: i-json-names-dev-zero
  kind: image
  note: the frame's JSON names /dev/zero as its depth image
  frame: [f, {depth_name: /dev/zero}]
  run: [perceive, f.json]
  exit: 2
  says: [device]
  seconds: 5
- id: i-json-names-fifo
  kind: image
  note: the frame's JSON names a FIFO nobody writes to as its colour image
  setup: [{fifo: c.fifo}]
  frame: [f, {depth: png_depth_ok, color_name: c.fifo}]
  run: [perceive, f.json]
  exit: 2
  says: [FIFO]
  seconds: 20
- id: env-home-is-a-file
  kind: environment
  note: SEMMEM_HOME names a regular file
  setup: [{write: [home.txt, "x\n"]}]
  env: {SEMMEM_HOME: "{tmp}/home.txt"}
  run: [scene, show]
  exit: 2
- id: env-memory-in-dev
  kind: environment
  note: SEMMEM_MEMORY names a new file in /dev
  env: {SEMMEM_MEMORY: /dev/semmem-heldout.sqlite3}
  run: [scene, show]
  exit: 2
  paths: {/dev/semmem-heldout.sqlite3: absent, /dev/semmem-heldout.sqlite3.lock: absent, /dev/semmem-heldout.owl: absent}
- id: env-memory-dev-null
  kind: environment
  note: --memory /dev/null
  run: [scene, show, --memory, /dev/null]
  exit: 2
  paths: {/dev/null: chardev, /dev/null.lock: absent}
- id: env-ontology-fifo
  kind: environment
  note: --ontology a FIFO nobody writes to, for a new memory
  setup: [{fifo: o.fifo}]
  run: [scene, show, --memory, new.sqlite3, --ontology, o.fifo]
  exit: 2
  paths: {o.fifo: fifo}
  seconds: 20
- id: env-query-limit-from-environment
  kind: environment
  note: SEMMEM_QUERY_TIME_LIMIT=1 with a six-way cross join
  env: {SEMMEM_QUERY_TIME_LIMIT: "1"}
  query: "SELECT (COUNT(*) AS ?n) WHERE { ?a ?b ?c . ?d ?e ?f . ?g ?h ?i . ?j ?k ?l . ?m ?n2 ?o . ?p ?q ?r }"
  run: [history, --memory, m.sqlite3, --sparql, q.rq]
  exit: 2
  says: [1 s]
  seconds: 5
- id: env-default-memory-as-output
  kind: environment
  note: the default memory (SEMMEM_HOME) given as -o, no --memory
  setup: [{mkdir: home}, {copy_memory: home/memory.sqlite3}]
  env: {SEMMEM_HOME: "{tmp}/home"}
  run: [export, -o, home/memory.sqlite3]
  exit: 2
  unchanged_memory: home/memory.sqlite3
- id: env-perceive-over-default-memory
  kind: environment
  note: perceive -o the default memory, refused before perceiving
  setup: [{mkdir: home}, {copy_memory: home/memory.sqlite3}]
  file: [c.pcd, pcd_binary_short]
  env: {SEMMEM_HOME: "{tmp}/home"}
  run: [perceive, c.pcd, -o, home/memory.sqlite3]
  exit: 2
  says: [memory]
  unchanged_memory: home/memory.sqlite3
  seconds: 5
