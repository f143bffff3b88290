# `pip install pre-commit && pre-commit install`: ruff checks and formats every commit, with
# the rules of pyproject.toml. The rev follows the ruff pinned in constraints.txt.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff-check
        args: [--fix]
        files: ^(bsviz|lessons|tests|benchmarks)/
      - id: ruff-format
        files: ^(bsviz|lessons|tests|benchmarks)/
