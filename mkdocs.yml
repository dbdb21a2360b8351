# The documentation site: `make docs` builds it into site/ (strict: any warning fails).
site_name: fcgrasp
site_description: Force-closure point grasps on 2D polygons, with a Rust core and a Python API.
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  hooks.py
  *.jsonl
theme:
  name: material
  features: [navigation.sections, content.code.copy]
hooks:
  - docs/hooks.py
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            show_signature_annotations: false
            merge_init_into_class: true
