site_name: Fluid-coupling test bench
site_description: A virtual test bench of a hydrodynamic coupling after Khatir, Bouchetara and Boutchicha (Mechanika, 2014)
docs_dir: docs
strict: true
# The hook is code, not a page.
exclude_docs: |
  hooks/

theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy

hooks:
  - docs/hooks/generated.py

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          # Read from the sources beside this file, not from whichever copy of the package is installed.
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            members_order: source
            heading_level: 3

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - Using the dashboard: dashboard.md
  - Teaching with it: teaching.md
  - The model: model.md
  - Measured data: measured.md
  - Serving a class: serving.md
  - Validation: validation.md
  - Performance: performance.md
  - Architecture: architecture.md
  - Contributing: contributing.md
  - API reference: api.md
