# Checks run by `git commit` once enabled with `.venv/bin/pre-commit install` (see the README's
# development section). Every hook is `local` / `language: system`: it runs the tools already installed by
# `make install` (.venv and frontend/node_modules), so committing needs no network and no hook downloads.
# The same commands as `make lint`.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check --force-exclude
        language: system
        types_or: [python, pyi]
        files: ^(backend|tests|bench|tools)/
      - id: ruff-format
        name: ruff format --check
        entry: .venv/bin/ruff format --check --force-exclude
        language: system
        types_or: [python, pyi]
        files: ^(backend|tests|bench|tools)/
      - id: mypy
        # as `make lint`: strict on the pure layers (backend/pyproject.toml has no [tool.mypy] section;
        # the packages and flags are these). Whole packages, not the staged files, so imports are checked.
        name: mypy --strict (science, figures)
        entry: .venv/bin/mypy --strict backend/dmhub/science backend/dmhub/figures
        language: system
        pass_filenames: false
        files: ^backend/dmhub/(science|figures)/.*\.py$
      - id: tsc
        name: frontend typecheck (tsc)
        entry: bash -c 'cd frontend && npm run --silent typecheck'
        language: system
        pass_filenames: false
        files: ^frontend/(src/|tsconfig.*\.json$|package\.json$)
      - id: eslint
        # ESLint itself comes with the frontend's dev dependencies (branch `feslint`); --no-install keeps
        # npx from downloading it when it is missing.
        name: frontend lint (eslint)
        entry: bash -c 'cd frontend && npx --no-install eslint .'
        language: system
        pass_filenames: false
        files: ^frontend/(src/|eslint\.config\.|package\.json$)
