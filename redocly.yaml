# Lint settings for openapi.yaml (`npx @redocly/cli lint`, run by the tests).
extends:
  - recommended
rules:
  # /livez, /readyz, /metrics and /openapi.yaml have no client error to report.
  operation-4xx-response: off
