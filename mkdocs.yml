# The documentation site. Build it with:  pip install -e ".[docs]" && mkdocs build --strict
# (--strict: every warning is an error). The reference pages are generated at build time by
# scripts/docs_pages.py (mkdocs-gen-files) and the API page by mkdocstrings from the docstrings.
site_name: Conveyor Twin
site_description: A MuJoCo digital twin of a smart roller conveyor, driven by linear and nonlinear MPC
site_url: ""
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: blue grey
      accent: deep orange

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - The stages of a run: stages.md
  - Using the twin:
      - Scenarios: scenarios.md
      - Outputs: outputs.md
      - Recordings: recordings.md
      - Sweeps: sweeps.md
      - Parcel flows: flows.md
      - Gymnasium: gymnasium.md
      - Virtual commissioning (OPC UA): commissioning.md
  - The models: models.md
  - Performance: performance.md
  - Extending the twin: extending.md
  - Reference:
      - Scenario keys: reference/scenario.md
      - Command line: reference/cli.md
      - Python API: reference/api.md
  - Development: development.md

plugins:
  - search
  - gen-files:
      scripts:
        - scripts/docs_pages.py
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_signature_annotations: true
            separate_signature: true
            signature_crossrefs: true
            members_order: source
            merge_init_into_class: true
            show_if_no_docstring: false
            heading_level: 3

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.superfences

validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn
