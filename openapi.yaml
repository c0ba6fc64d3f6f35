openapi: 3.1.0
info:
  title: sketchlift
  version: 1.0.0
  summary: Interprets artists' drawings as the 3D shapes they intend.
  description: |
    A stateless HTTP/JSON service. Three systems share one solver core:
    design-driven quadrangulation of 3D curve networks, character canvases from
    cartoon drawings, and character poses from gesture drawings.

    Conventions (see the wire contract):
    - Drawing frame: `x` right, `y` down, in SVG user units after `viewBox` and
      transforms; `z` is depth away from the viewer; the view is orthographic along `+z`.
    - glTF output maps the drawing frame to glTF's Y-up frame by `(x, y, z) -> (x, -y, -z)`.
    - Indices are 0-based. Quads and triangles are counter-clockwise seen from outside.
    - The same request with the same options gives a byte-identical response, except
      for the timing fields `stats.solve_ms`.
    - Output format by `?format=` (`json` default, `obj`, `glb`, `gltf`) or by an
      `Accept` header naming one of those media types; `?format=` wins.
    - Every response carries `X-Request-Id`, echoed from the request when it is a
      sane token (at most 128 characters of `A-Z a-z 0-9 . _ -`), else generated.
    - Every error is `application/problem+json` (RFC 9457).
  license:
    name: Proprietary
    identifier: LicenseRef-sketchlift
servers:
  - url: http://127.0.0.1:8080
    description: local `make run`
security:
  - {}
  - bearer: []
tags:
  - name: solvers
    description: The three sketch-to-3D solvers.
  - name: operations
    description: Health, readiness, metrics and this document; never need a token.
paths:
  /livez:
    get:
      tags: [operations]
      operationId: livez
      summary: 200 while the process runs.
      security: [{}]
      responses:
        "200":
          description: alive
          headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Health" }
  /readyz:
    get:
      tags: [operations]
      operationId: readyz
      summary: 200 when accepting work, 503 while draining.
      security: [{}]
      responses:
        "200":
          description: ready
          headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
          content:
            application/json:
              schema: { $ref: "#/components/schemas/Health" }
        "503": { $ref: "#/components/responses/Unavailable" }
  /metrics:
    get:
      tags: [operations]
      operationId: metrics
      summary: Prometheus text format 0.0.4.
      description: |
        Requests by route and status, a latency histogram by route, in-flight solves,
        queue depth and solver seconds by stage.
      security: [{}]
      responses:
        "200":
          description: metrics
          headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
          content:
            text/plain:
              schema: { type: string }
  /openapi.yaml:
    get:
      tags: [operations]
      operationId: openapi
      summary: This specification.
      security: [{}]
      responses:
        "200":
          description: the OpenAPI document
          headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
          content:
            application/yaml:
              schema: { type: string }
  /v1/quadrangulate:
    post:
      tags: [solvers]
      operationId: quadrangulate
      summary: Surface a network of closed 3D design curves with a watertight quad mesh.
      description: |
        Each closed cycle that is marked (or found) is surfaced by quads whose iso-lines
        follow the designer's flow lines (thesis chapter 3). `mesh` is one welded mesh for
        the whole network: a vertex on a shared curve appears once.
      parameters:
        - $ref: "#/components/parameters/format"
        - name: diagnostics
          in: query
          required: false
          description: "`svg` adds `diagnostics.svg` to the JSON response: each cycle's segmentation, pairs and quad layout."
          schema: { type: string, enum: [svg] }
        - $ref: "#/components/parameters/X-Request-Id"
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/QuadrangulateRequest" }
            example:
              curves:
                - { id: top, points: [[0, 0, 0], [0.5, 0, 0.1], [1, 0, 0]] }
                - { id: right, points: [[1, 0, 0], [1, 1, 0]] }
                - { id: bottom, points: [[0, 1, 0], [1, 1, 0]] }
                - { id: left, points: [[0, 1, 0], [0, 0, 0]] }
              cycles: [[top, right, -bottom, left]]
              options: { edge_length: 0.02, max_seconds: 30 }
          model/obj:
            schema:
              type: string
              description: "`v x y z` and `l i j ...` records (1-based; each `l` a polyline). Cycles are found."
      responses:
        "200":
          description: the quad mesh and its layout
          headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
          content:
            application/json:
              schema: { $ref: "#/components/schemas/QuadrangulateResponse" }
            model/obj:
              schema: { type: string, description: "`v` and `f` records, quads kept." }
            model/gltf-binary:
              schema: { type: string, format: binary }
            model/gltf+json:
              schema: { type: object, description: "glTF 2.0 with buffers embedded as data URIs." }
        "400": { $ref: "#/components/responses/BadRequest" }
        "401": { $ref: "#/components/responses/Unauthorized" }
        "413": { $ref: "#/components/responses/TooLarge" }
        "415": { $ref: "#/components/responses/UnsupportedMediaType" }
        "422": { $ref: "#/components/responses/Unprocessable" }
        "503": { $ref: "#/components/responses/Unavailable" }
        "504": { $ref: "#/components/responses/Timeout" }
        "500": { $ref: "#/components/responses/Internal" }
  /v1/build-canvas:
    post:
      tags: [solvers]
      operationId: buildCanvas
      summary: A rigged 3D character canvas from a cartoon drawing and a posed skeleton.
      description: |
        Generalized surfaces of revolution around the bones (thesis chapter 4), rigged to
        the skeleton: the drawing is segmented into per-bone outlines (near-to-far, Gestalt
        continuity), a curve skeleton is centred in them, and rings of `ring_vertices`
        vertices are surfaced by one constrained QP. The mesh is in the drawing frame.
        `format=glb` gives a rigged glTF (skin whose joints are the skeleton, inverse bind
        matrices, JOINTS_0/WEIGHTS_0), drawing frame mapped to glTF's Y-up frame. 422 names
        the joint (`/skeleton/joints/<i>/...`: not a tree, repeated names, zero-length bones,
        joints off the drawing) or the stroke (`/drawing/strokes/<i>`: no bone can claim it).
      parameters:
        - $ref: "#/components/parameters/format"
        - name: diagnostics
          in: query
          required: false
          description: "`svg` adds `diagnostics.svg` to the JSON response: the segmentation drawn over the drawing in bone colours, with the skeleton and curve skeleton."
          schema: { type: string, enum: [svg] }
        - $ref: "#/components/parameters/X-Request-Id"
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/BuildCanvasRequest" }
            example:
              drawing: { strokes: [[[25, 100], [40, 85], [200, 85], [215, 100], [200, 115], [40, 115], [25, 100]]] }
              skeleton:
                joints:
                  - { name: shoulder, parent: null, position: [40, 100, 50] }
                  - { name: elbow, parent: shoulder, position: [120, 100, 50] }
                  - { name: hand, parent: elbow, position: [200, 100, 50] }
              options: { ring_vertices: 30, max_seconds: 30 }
      responses:
        "200":
          description: the canvas mesh, its skin and the drawing segmentation
          headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
          content:
            application/json:
              schema: { $ref: "#/components/schemas/BuildCanvasResponse" }
            model/obj:
              schema: { type: string }
            model/gltf-binary:
              schema: { type: string, format: binary }
            model/gltf+json:
              schema: { type: object }
        "400": { $ref: "#/components/responses/BadRequest" }
        "401": { $ref: "#/components/responses/Unauthorized" }
        "413": { $ref: "#/components/responses/TooLarge" }
        "415": { $ref: "#/components/responses/UnsupportedMediaType" }
        "422": { $ref: "#/components/responses/Unprocessable" }
        "503": { $ref: "#/components/responses/Unavailable" }
        "504": { $ref: "#/components/responses/Timeout" }
        "500": { $ref: "#/components/responses/Internal" }
  /v1/pose-from-gesture:
    post:
      tags: [solvers]
      operationId: poseFromGesture
      summary: The 3D pose a gesture drawing conveys, for a rigged glTF character.
      description: |
        Thesis chapter 5. The skeleton is embedded in the drawing (circle-contour
        alignment, bone-contour consistency, exact dynamic program over the skeleton tree),
        refined, and lifted to 3D over joint rotations with depth orders from T-junctions.
        `format=glb` (or `gltf`) returns the input rig with its joint nodes set to the pose;
        `format=obj` is refused (422). Bad rigs (no skin, skin joints that are not one tree,
        a file or URL reference) and drawings (no strokes, far off the rig's scale at the
        given `camera.scale`) are 422 naming the field.

        **Experimental.** On the ground-truth suite its poses are still farther from the
        drawn pose than the bind pose is. A server started without `--experimental` answers
        this route with 404 problem+json saying so.
      parameters:
        - $ref: "#/components/parameters/format"
        - name: diagnostics
          in: query
          required: false
          description: "`svg` adds `diagnostics.svg` to the JSON response: the drawing with the embedded skeleton, the joint circles and the contour matched to each bone."
          schema: { type: string, enum: [svg] }
        - $ref: "#/components/parameters/X-Request-Id"
      requestBody:
        required: true
        content:
          application/json:
            schema: { $ref: "#/components/schemas/PoseFromGestureRequest" }
          multipart/form-data:
            schema:
              type: object
              required: [rig, drawing]
              additionalProperties: false
              properties:
                rig: { type: string, format: binary, description: "GLB bytes (or glTF JSON with data: URIs)" }
                drawing: { type: string, description: SVG document }
      responses:
        "200":
          description: the pose
          headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
          content:
            application/json:
              schema: { $ref: "#/components/schemas/PoseFromGestureResponse" }
            model/gltf-binary:
              schema: { type: string, format: binary }
            model/gltf+json:
              schema: { type: object }
        "400": { $ref: "#/components/responses/BadRequest" }
        "401": { $ref: "#/components/responses/Unauthorized" }
        "404": { $ref: "#/components/responses/NotFound" }
        "413": { $ref: "#/components/responses/TooLarge" }
        "415": { $ref: "#/components/responses/UnsupportedMediaType" }
        "422": { $ref: "#/components/responses/Unprocessable" }
        "503": { $ref: "#/components/responses/Unavailable" }
        "504": { $ref: "#/components/responses/Timeout" }
        "500": { $ref: "#/components/responses/Internal" }
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: Required on /v1 routes when the server is started with SKETCHLIFT_API_KEY.
  parameters:
    format:
      name: format
      in: query
      required: false
      description: Output format; wins over `Accept`.
      schema: { type: string, enum: [json, obj, glb, gltf], default: json }
    X-Request-Id:
      name: X-Request-Id
      in: header
      required: false
      description: Echoed back when it is a sane token, else a new id is made.
      schema: { type: string, maxLength: 128, pattern: "^[A-Za-z0-9._-]+$" }
  headers:
    X-Request-Id:
      description: The request id (echoed or generated); also the `instance` of problems.
      schema: { type: string }
    Retry-After:
      description: Seconds after which to try again.
      schema: { type: integer, minimum: 1 }
  responses:
    BadRequest:
      description: body is not parseable (JSON, SVG, OBJ, glTF syntax)
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    Unauthorized:
      description: an API key is configured and the request lacks the right bearer token
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    NotFound:
      description: no such route (or its solver is not shipped in this version)
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    TooLarge:
      description: >-
        body or a count (points, curves, strokes, joints, triangles) over its limit, or the
        request's estimated peak memory over the server's --max-request-memory (the problem's
        pointer names the field that drives it, e.g. /options/edge_length)
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    UnsupportedMediaType:
      description: media type not accepted by the endpoint
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    Unprocessable:
      description: |
        well-formed but unusable: wrong types, NaN/Inf, degenerate or inconsistent geometry,
        a skeleton that is not a tree, a rig without a skin, or a cycle the solver cannot surface
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    Unavailable:
      description: overloaded (admission queue full) or shutting down
      headers:
        X-Request-Id: { $ref: "#/components/headers/X-Request-Id" }
        Retry-After: { $ref: "#/components/headers/Retry-After" }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    Timeout:
      description: the compute deadline (`options.max_seconds` or the server default) ran out
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
    Internal:
      description: a defect; never the answer to bad input
      headers: { X-Request-Id: { $ref: "#/components/headers/X-Request-Id" } }
      content: { application/problem+json: { schema: { $ref: "#/components/schemas/Problem" } } }
  schemas:
    Health:
      type: object
      required: [status]
      properties:
        status: { type: string, enum: [alive, ready] }
    Problem:
      type: object
      description: RFC 9457 problem details.
      required: [type, title, status]
      properties:
        type: { type: string, examples: ["/problems/invalid-input"] }
        title: { type: string, examples: ["Invalid input"] }
        status: { type: integer, minimum: 400, maximum: 599 }
        detail: { type: string }
        instance: { type: string, description: the request id }
        errors:
          type: array
          items:
            type: object
            required: [pointer, message]
            properties:
              pointer: { type: string, description: "JSON pointer into the request, e.g. /cycles/2/1" }
              message: { type: string }
    Point3:
      type: array
      items: { type: number }
      minItems: 3
      maxItems: 3
    Point2:
      type: array
      items: { type: number }
      minItems: 2
      maxItems: 2
    Quaternion:
      type: array
      description: "[x, y, z, w]"
      items: { type: number }
      minItems: 4
      maxItems: 4
    Curve:
      type: object
      required: [points]
      properties:
        id: { type: string, description: "unique; default: the index as a string" }
        points:
          type: array
          minItems: 2
          items: { $ref: "#/components/schemas/Point3" }
          description: A polyline; closed when its first and last points coincide.
    QuadrangulateRequest:
      type: object
      required: [curves]
      properties:
        curves:
          type: array
          minItems: 1
          items: { $ref: "#/components/schemas/Curve" }
        cycles:
          type: array
          description: |
            Each an ordered loop of curve ids; `-id` walks a curve backwards. Consecutive
            curves must meet end to end (within a tolerance relative to the network size).
            Left out: the cycles are found from the network (junctions snapped, loops traced).
          items:
            type: array
            minItems: 1
            items: { type: string }
        holes:
          type: array
          description: |
            Faces with holes (thesis 3.4): each `[outer_cycle, hole_cycle]`, indices into
            `cycles` (so `holes` needs explicit `cycles`). The outer cycle is surfaced as one
            face with all its holes (each bridged to the face by a straight segment and meshed
            as one cycle, welded across the bridge); a hole cycle is a boundary only and is not
            surfaced on its own (name its curves again as another cycle to fill it; the two
            faces weld along them). In the response, the outer cycle's entry reports the
            bridged face's segments, pairs and patches; a hole's entry has `segments` 0,
            `pairs` [] and `patches` 0. 422 at `/holes/<k>/<0|1>` for an unknown cycle, a cycle
            as its own hole, a hole listed twice, a hole that has holes, or a hole not inside
            its outer face.
          items:
            type: array
            minItems: 2
            maxItems: 2
            items: { type: integer, minimum: 0 }
          example: [[0, 1]]
        options:
          type: object
          properties:
            edge_length:
              type: number
              exclusiveMinimum: 0
              description: "target quad edge length (default: 1/50 of the bounding-box diagonal)"
            max_seconds:
              type: number
              exclusiveMinimum: 0
              description: compute deadline; the server's default and cap apply
            seed: { type: integer, description: seed of any randomised step }
    Mesh:
      type: object
      required: [vertices, faces]
      properties:
        vertices:
          type: array
          items: { $ref: "#/components/schemas/Point3" }
        faces:
          type: array
          items:
            type: array
            items: { type: integer, minimum: 0 }
            minItems: 3
            maxItems: 4
    QuadrangulateResponse:
      type: object
      required: [mesh, patches, cycles, t_junctions, stats]
      properties:
        mesh: { $ref: "#/components/schemas/Mesh" }
        patches:
          type: array
          items:
            type: object
            required: [cycle, corners, grid]
            properties:
              cycle: { type: integer, minimum: 0 }
              corners:
                type: array
                description: indices into mesh.vertices
                items: { type: integer, minimum: 0 }
                minItems: 4
                maxItems: 4
              grid:
                type: array
                description: "[nu, nv]"
                items: { type: integer, minimum: 1 }
                minItems: 2
                maxItems: 2
        cycles:
          type: array
          items:
            type: object
            required: [curves, segments, pairs, patches, irregular_vertices, matching_cost]
            properties:
              curves: { type: array, items: { type: string } }
              segments: { type: integer, minimum: 0 }
              pairs:
                type: array
                items:
                  type: array
                  items: { type: integer, minimum: 0 }
                  minItems: 2
                  maxItems: 2
              patches: { type: integer, minimum: 0 }
              irregular_vertices: { type: integer, minimum: 0 }
              matching_cost: { type: number }
              surfaced:
                type: boolean
                description: >-
                  present (false) only for a found cycle (the request named no cycles) that
                  is not surfaced; it has no patches, and `reason` and `problem` say why.
                  Faces that cycle finding traced but did not keep come after the other
                  cycles, so `patches[].cycle` indices are unaffected by them
              reason:
                type: string
                description: >-
                  present with `surfaced` false. The layouter found no valid quad layout
                  (`no quad layout`) or its quads fold (`quads fold`); or cycle finding left
                  the traced face out: it walks a curve or junction twice (`not simple`),
                  turns clockwise like an open border, along curves that bound no other face (`turns right`),
                  runs round part of the network (`winds around`), or is a sliver between
                  strokes drawn along each other (`thinner than min_width`)
                enum: [no quad layout, quads fold, not simple, turns right, winds around, thinner than min_width]
              problem: { type: string, description: "present with `surfaced` false: the reason in a sentence" }
              fallback_layout:
                type: boolean
                description: >-
                  present (true) only when the thesis' matching could not lay the cycle out
                  without folding and a simpler layout was used instead: one patch on its four
                  sharpest corners, or its sides halved round one vertex
              t_junctions:
                type: integer
                minimum: 1
                description: present when some of `t_junctions[].vertices` belong to this cycle; their number
        t_junctions:
          type: array
          description: >-
            where the mesh keeps T-junctions and why (empty when `stats.t_junctions` is 0);
            together the entries' `vertices` are the `stats.t_junctions` vertices the mesh check
            finds. One entry per pair of opposite patch sides meshed with different interval
            counts (the coarser side resampled on its own), or per cycle for T-junctions on no
            such side
          items:
            type: object
            required: [cycle, patch, side, curves, intervals, vertices, reason, problem]
            properties:
              cycle: { type: integer, minimum: 0 }
              patch: { type: integer, minimum: -1, description: "index into patches; -1 with `unshared boundary`" }
              side: { type: integer, minimum: -1, maximum: 3, description: "the coarser side of the patch (side k runs from corner k); -1 with `unshared boundary`" }
              curves:
                type: array
                description: ids of the curves the T-junction vertices lie on
                items: { type: string }
              intervals:
                type: array
                description: "[count of the coarser side as its neighbour meshes it, the finer count it is meshed with]; [0, 0] with `unshared boundary`"
                items: { type: integer, minimum: 0 }
                minItems: 2
                maxItems: 2
              vertices:
                type: array
                description: indices into mesh.vertices of its T-junctions
                items: { type: integer, minimum: 0 }
              reason:
                type: string
                description: >-
                  why the pair of sides is not joined by a transition patch: both pairs of the
                  patch's sides differ (`both pairs unequal`), the difference is odd (`odd
                  mismatch`), the rows between them absorb less than the difference (`too few
                  rows`), or transition patches are off (`transition patches off`); or the
                  boundaries of two cycles run along each other on curves they do not share
                  (`unshared boundary`; given cycles are not snapped)
                enum: [transition patches off, both pairs unequal, odd mismatch, too few rows, unshared boundary]
              problem: { type: string, description: "the reason in a sentence, with the counts and why the interval assignment left them unequal" }
        stats:
          type: object
          required: [cycles, patches, quads, vertices, irregular_vertices, t_junctions, watertight, solve_ms]
          properties:
            cycles: { type: integer, minimum: 0 }
            patches: { type: integer, minimum: 0 }
            quads: { type: integer, minimum: 0 }
            vertices: { type: integer, minimum: 0 }
            irregular_vertices: { type: integer, minimum: 0 }
            t_junctions: { type: integer, minimum: 0 }
            watertight: { type: boolean }
            unsurfaced_cycles:
              type: integer
              minimum: 1
              description: present when some found cycles have `surfaced` false
            solve_ms: { type: number, minimum: 0 }
        diagnostics:
          type: object
          description: present with `?diagnostics=svg`
          properties:
            svg: { type: string }
    Drawing:
      type: object
      description: "`svg` or `strokes`, in the drawing frame."
      oneOf:
        - type: object
          required: [svg]
          properties:
            svg: { type: string, description: an SVG document }
        - type: object
          required: [strokes]
          properties:
            strokes:
              type: array
              minItems: 1
              items:
                type: array
                minItems: 2
                items: { $ref: "#/components/schemas/Point2" }
    SkeletonJoint:
      type: object
      required: [name, position]
      properties:
        name: { type: string }
        parent: { type: [string, "null"], description: another joint's name; null for the root }
        position: { $ref: "#/components/schemas/Point3" }
    BuildCanvasRequest:
      type: object
      required: [drawing, skeleton]
      properties:
        drawing: { $ref: "#/components/schemas/Drawing" }
        skeleton:
          type: object
          required: [joints]
          properties:
            joints:
              type: array
              minItems: 2
              description: a tree (one root); positions in the drawing frame; bones are parent-child pairs
              items: { $ref: "#/components/schemas/SkeletonJoint" }
        options:
          type: object
          additionalProperties: false
          properties:
            ring_vertices: { type: integer, minimum: 8, maximum: 240, default: 30, description: vertices per ring (thesis 4.6) }
            symmetric:
              type: array
              description: |
                joint pairs whose parts should get matching shapes (thesis' global symmetry):
                the radii of corresponding rings of the bones ending at the two joints are averaged
              items:
                type: array
                items: { type: string }
                minItems: 2
                maxItems: 2
            max_seconds: { type: number, exclusiveMinimum: 0, description: compute deadline; the server's default and cap apply }
            seed: { type: integer, description: accepted; the pipeline has no randomised step }
    BuildCanvasResponse:
      type: object
      required: [mesh, skin, segmentation, curve_skeleton, stats]
      properties:
        mesh:
          allOf:
            - $ref: "#/components/schemas/Mesh"
            - type: object
              properties:
                bone:
                  type: array
                  description: per vertex, index into the bones (in joint order of the child)
                  items: { type: integer, minimum: 0 }
                uv:
                  type: array
                  description: per vertex, (angle around the bone / 2 pi, position along it 0..1)
                  items: { $ref: "#/components/schemas/Point2" }
        skin:
          type: object
          required: [joints, indices, weights]
          properties:
            joints: { type: array, items: { type: string } }
            indices:
              type: array
              items: { type: array, items: { type: integer, minimum: 0 }, minItems: 4, maxItems: 4 }
            weights:
              type: array
              items: { type: array, items: { type: number }, minItems: 4, maxItems: 4 }
        segmentation:
          type: array
          items:
            type: object
            required: [stroke, from, to, bone]
            properties:
              stroke: { type: integer, minimum: 0 }
              from: { type: number, minimum: 0, maximum: 1 }
              to: { type: number, minimum: 0, maximum: 1 }
              bone: { type: array, items: { type: string }, minItems: 2, maxItems: 2, description: "[parent, child] joint names" }
              side:
                type: string
                enum: [left, right, tip]
                description: walking the bone parent -> child on the page, the walker's left or right hand; tip beyond a terminal joint
        curve_skeleton:
          type: array
          items:
            type: object
            required: [bone, points]
            properties:
              bone: { type: array, items: { type: string }, minItems: 2, maxItems: 2 }
              points: { type: array, items: { $ref: "#/components/schemas/Point3" } }
        stats:
          type: object
          properties:
            vertices: { type: integer }
            faces: { type: integer }
            bones: { type: integer }
            trajectories: { type: integer, description: rings (curve-skeleton vertices) }
            ring_vertices: { type: integer }
            fused_joints: { type: integer, description: joints where two parts share a quad strip }
            segmentation_restarts: { type: integer, description: taboo-list restarts of the segmentation }
            qp:
              type: object
              description: sizes and iterations of the curve-skeleton and surfacing QPs
              additionalProperties: { type: integer }
            stage_ms:
              type: object
              properties:
                segmentation: { type: number }
                curve_skeleton: { type: number }
                surfacing: { type: number }
            solve_ms: { type: number }
        diagnostics:
          type: object
          properties:
            svg: { type: string, description: "with ?diagnostics=svg" }
    PoseFromGestureRequest:
      type: object
      required: [rig, drawing]
      additionalProperties: false
      properties:
        rig:
          description: A skinned glTF rig; never allowed to name a file or URL (422).
          oneOf:
            - type: object
              required: [glb_base64]
              additionalProperties: false
              properties:
                glb_base64: { type: string, contentEncoding: base64 }
            - type: object
              required: [gltf]
              additionalProperties: false
              properties:
                gltf: { type: object, description: "glTF 2.0 JSON with every buffer a data: URI" }
        drawing: { $ref: "#/components/schemas/Drawing" }
        camera:
          type: object
          additionalProperties: false
          properties:
            scale:
              type: number
              exclusiveMinimum: 0
              description: "drawing units per model unit; left out: estimated, and returned"
        options:
          type: object
          additionalProperties: false
          properties:
            candidates: { type: integer, minimum: 1, maximum: 10, default: 1 }
            max_seconds: { type: number, exclusiveMinimum: 0 }
            seed: { type: integer, minimum: 0, maximum: 4294967295, default: 1 }
    PosedJoint:
      type: object
      required: [name, node, rotation, translation, position]
      properties:
        name: { type: string }
        node: { type: integer, minimum: 0 }
        rotation: { $ref: "#/components/schemas/Quaternion" }
        translation: { $ref: "#/components/schemas/Point3" }
        position: { $ref: "#/components/schemas/Point3" }
    PoseFromGestureResponse:
      type: object
      required: [joints, embedding_2d, view_from_model, camera, candidates, stats]
      properties:
        joints:
          type: array
          description: one per skin joint, in skins[0].joints order
          items: { $ref: "#/components/schemas/PosedJoint" }
        embedding_2d:
          type: array
          items:
            type: object
            required: [name, position]
            properties:
              name: { type: string }
              position: { $ref: "#/components/schemas/Point2" }
        view_from_model:
          type: array
          description: column-major 4x4 from the posed rig's world to the drawing frame
          items: { type: number }
          minItems: 16
          maxItems: 16
        camera:
          type: object
          required: [scale]
          properties:
            scale: { type: number, description: drawing units per model unit }
            estimated: { type: boolean, description: true when camera.scale was left out }
        candidates:
          type: array
          description: distinct readings (mirror, front/back), best first; the first is `joints`
          minItems: 1
          items:
            type: object
            required: [joints, score]
            properties:
              joints: { type: array, items: { $ref: "#/components/schemas/PosedJoint" } }
              score: { type: number, description: lower is better }
              facing: { type: number, description: "cosine between the character's front and the direction to the viewer" }
        stats:
          type: object
          required: [coverage, solve_ms]
          properties:
            coverage: { type: number, description: fraction of contour samples explained by the embedding }
            overlaps: { type: integer }
            assignments_tried: { type: integer }
            joints: { type: integer }
            embedded_joints: { type: integer }
            samples: { type: integer }
            bridges: { type: integer }
            t_junctions: { type: integer }
            depth_orders: { type: integer }
            depth_orders_violated: { type: integer }
            solve_ms: { type: number }
            stages_ms:
              type: object
              additionalProperties: { type: number }
        diagnostics:
          type: object
          description: present with `?diagnostics=svg`
          properties:
            svg: { type: string }
