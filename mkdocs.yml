# The documentation site: `make docs` (or `mkdocs build --strict`, `mkdocs serve`).
#
# MkDocs Material + mkdocstrings, because the API is Python: docstrings (Markdown-friendly
# prose with a few reST roles, handled by docs/griffe_ukiyoe.py) and a .pyi stub for the native
# module, which mkdocstrings renders directly; Material gives search, a gallery layout (grids,
# admonitions, tabs) and a dark mode with no theme work.
#
# docs/hooks.py renders the figures with the package itself before each build
# (docs/gen_figures.py, into docs/figures/, which is not committed) and generates the CLI
# reference and the gallery from the code, so nothing on the site can drift from it.
site_name: ukiyoe
site_description: Real-time Japanese ukiyo-e woodblock-print rendering of 3D triangle meshes
repo_name: ukiyoe
copyright: >-
  After Brown &amp; Arandjelović, <em>Making Japanese Ukiyo-e Art 3D in Real-Time</em>
  (Sci 2020, CC BY 4.0)

docs_dir: docs
exclude_docs: |
  *.py
  __pycache__/
  figures/*.json
  figures/examples/*.json

hooks:
  - docs/hooks.py

# `mkdocs serve` rebuilds (and the hook re-renders the figures) when the package, the examples
# or the benchmarks change, not only the pages.
watch:
  - python/ukiyoe
  - examples
  - BENCHMARKS.md

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - navigation.indexes
    - toc.follow
    - search.suggest
    - search.highlight
    - content.code.copy
  palette:
    - media: "(prefers-color-scheme: light)"
      scheme: default
      primary: indigo
      accent: deep orange
      toggle:
        icon: material/weather-night
        name: Dark mode
    - media: "(prefers-color-scheme: dark)"
      scheme: slate
      primary: indigo
      accent: deep orange
      toggle:
        icon: material/weather-sunny
        name: Light mode

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - How it works:
      - Lines, stage by stage: pipeline.md
      - Colour styles: colour.md
  - Gallery: examples.md
  - Batch rendering: batch.md
  - Performance and coherence: performance.md
  - Command line: cli.md
  - API reference:
      - api/index.md
      - Scene and meshes: api/scene.md
      - Camera: api/camera.md
      - Renderer and frames: api/rendering.md
      - Styles: api/styles.md
      - Stages: api/stages.md
      - Coherence measures: api/coherence.md
      - Viewer: api/viewer.md
      - Batch rendering: api/batch.md
      - Errors: api/errors.md

markdown_extensions:
  - abbr
  - admonition
  - attr_list
  - def_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight:
      anchor_linenums: true
  - pymdownx.inlinehilite
  - pymdownx.superfences
  - pymdownx.tabbed:
      alternate_style: true
  - pymdownx.snippets:
      # BENCHMARKS.md and docs/snippets/ are included from the repository root (this file's
      # folder, wherever mkdocs runs from); a missing file fails the build.
      base_path: [!relative $config_dir]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            extensions:
              - docs/griffe_ukiyoe.py:ReSTHabits
            docstring_style: google
            docstring_section_style: list
            filters: ["!^_"]
            members_order: source
            merge_init_into_class: true
            separate_signature: true
            show_signature_annotations: true
            signature_crossrefs: true
            show_root_heading: true
            show_root_full_path: true
            show_symbol_type_heading: true
            show_symbol_type_toc: true
            show_source: false
            show_bases: true
            show_if_no_docstring: false
            heading_level: 2
