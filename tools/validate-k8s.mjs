// Validates every Kubernetes manifest under a directory against the Kubernetes OpenAPI
// schemas (npm kubernetes-models). Each YAML document must have an apiVersion and kind the
// models know, and pass their validate(). Exits 1 naming each failure.
// Usage: node tools/validate-k8s.mjs docker/k8s
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { parseAllDocuments } from "yaml";

/// The kubernetes-models module of apiVersion + kind ("apps/v1" -> apps/v1, "v1" -> v1).
function modelPath(apiVersion, kind) {
  return `kubernetes-models/${apiVersion}/${kind}`;
}

async function validate(file, index, manifest) {
  const where = `${file} document ${index}`;
  if (!manifest || typeof manifest.apiVersion !== "string" || typeof manifest.kind !== "string")
    return [`${where}: no apiVersion/kind`];
  const name = `${manifest.kind} ${manifest.metadata?.name ?? "(unnamed)"}`;
  let Model;
  try {
    Model = (await import(modelPath(manifest.apiVersion, manifest.kind)))[manifest.kind];
  } catch {
    return [`${where}: unknown kind ${manifest.apiVersion} ${manifest.kind}`];
  }
  try {
    new Model(manifest).validate();
  } catch (error) {
    return [`${where} (${name}): ${error.message}`];
  }
  console.log(`ok ${file}: ${manifest.apiVersion} ${name}`);
  return [];
}

const dir = process.argv[2];
if (!dir) {
  console.error("usage: node validate-k8s.mjs DIR");
  process.exit(2);
}
const files = readdirSync(dir).filter((f) => /\.ya?ml$/.test(f)).sort();
const failures = [];
let documents = 0;
for (const file of files) {
  const parsed = parseAllDocuments(readFileSync(join(dir, file), "utf8"));
  for (const [i, doc] of parsed.entries()) {
    if (doc.errors.length) {
      failures.push(`${file} document ${i}: YAML ${doc.errors[0].message}`);
      continue;
    }
    const manifest = doc.toJS();
    if (manifest === null) continue;  // an empty document (a trailing ---)
    ++documents;
    failures.push(...(await validate(file, i, manifest)));
  }
}
if (documents === 0) failures.push(`no manifests found in ${dir}`);
for (const f of failures) console.error(`FAIL ${f}`);
process.exit(failures.length ? 1 : 0);
