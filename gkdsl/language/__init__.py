"""The .gk language: grammar, parse tree to positioned AST, name resolution to the IR."""
