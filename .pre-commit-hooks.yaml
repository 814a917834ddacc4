# Use from another repository's .pre-commit-config.yaml:
#   - repo: <this repository>
#     rev: <a tag or commit>
#     hooks:
#       - id: gkdsl-check
#         exclude: ^specs/lib/      # files that only hold shared declarations
- id: gkdsl-check
  name: gkdsl check
  description: Prove that changed .gk task models still keep the properties they declare.
  entry: gkdsl check
  language: python
  files: \.gk$
  require_serial: true
- id: gkdsl-fmt
  name: gkdsl fmt
  description: Fail when a changed .gk spec is not in the canonical layout (`gkdsl fmt FILE` fixes it).
  entry: gkdsl fmt --check
  language: python
  files: \.gk$
