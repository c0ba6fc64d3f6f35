// Checks real responses against openapi.yaml (test tooling only; never used at runtime).
// Usage: node check-openapi-response.mjs OPENAPI.yaml CASES.json
// CASES.json: [{ "path": "/v1/quadrangulate", "method": "post", "status": 200,
//                "content_type": "application/json", "body_file": "resp.json" }, ...]
// Prints one line per case; exits 1 if any response does not match its schema.
import { readFileSync } from "node:fs";
import { parse } from "yaml";
import Ajv2020 from "ajv/dist/2020.js";

const [specPath, casesPath] = process.argv.slice(2);
if (!specPath || !casesPath) {
  console.error("usage: check-openapi-response.mjs OPENAPI.yaml CASES.json");
  process.exit(2);
}
const spec = parse(readFileSync(specPath, "utf8"));
const cases = JSON.parse(readFileSync(casesPath, "utf8"));

const ajv = new Ajv2020({ strict: false, allErrors: true });
ajv.addFormat("binary", true);
// Register the whole document so "#/components/schemas/X" refs resolve.
ajv.addSchema({ $id: "openapi", components: spec.components }, "openapi");
const toAjvRefs = (node) => {
  if (Array.isArray(node)) return node.map(toAjvRefs);
  if (node && typeof node === "object") {
    const out = {};
    for (const [k, v] of Object.entries(node))
      out[k] = k === "$ref" && typeof v === "string" && v.startsWith("#/") ? "openapi" + v : toAjvRefs(v);
    return out;
  }
  return node;
};
ajv.removeSchema("openapi");
ajv.addSchema({ $id: "openapi", components: toAjvRefs(spec.components) });

const deref = (obj) => {
  while (obj && obj.$ref) {
    const parts = obj.$ref.replace(/^#\//, "").split("/");
    obj = parts.reduce((o, k) => o[k.replace(/~1/g, "/").replace(/~0/g, "~")], spec);
  }
  return obj;
};

let failures = 0;
for (const c of cases) {
  const op = spec.paths?.[c.path]?.[c.method.toLowerCase()];
  const label = `${c.method.toUpperCase()} ${c.path} ${c.status} ${c.content_type}`;
  if (!op) { console.log(`FAIL ${label}: no such operation`); failures++; continue; }
  const response = deref(op.responses?.[String(c.status)]);
  if (!response) { console.log(`FAIL ${label}: status not documented`); failures++; continue; }
  const media = response.content?.[c.content_type.split(";")[0].trim()];
  if (!media) { console.log(`FAIL ${label}: media type not documented`); failures++; continue; }
  if (!c.content_type.includes("json")) { console.log(`ok   ${label} (media type documented)`); continue; }
  const validate = ajv.compile(toAjvRefs(media.schema ?? {}));
  const body = JSON.parse(readFileSync(c.body_file, "utf8"));
  if (validate(body)) {
    console.log(`ok   ${label}`);
  } else {
    failures++;
    console.log(`FAIL ${label}: ${ajv.errorsText(validate.errors)}`);
  }
}
process.exit(failures ? 1 : 0);
