site_name: parastiff
site_description: Elastostatic stiffness of US/UPS parallel manipulators from their robot models
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
nav:
  - Home: index.md
  - Guide: guide.md
  - Examples: examples.md
  - Models:
      - The model format: model-format.md
      - Importing descriptions: importing.md
      - Legs as they are built: legs.md
  - Analyses:
      - Under real loads: loads.md
      - Natural frequencies: modes.md
      - Dynamics: dynamics.md
      - Over the workspace: workspace.md
      - Stiffness about any point: reference-point.md
      - Design synthesis: design.md
  - In the browser:
      - The viewer: viewer.md
      - The inspector: inspector.md
  - Trust:
      - Validation: validation.md
      - The paper's Table 3: paper-comparison.md
      - Reliability: reliability.md
  - Architecture: architecture.md
  - API reference:
      - reference/index.md
      - Loading and the mechanism: reference/mechanism.md
      - Stiffness results: reference/stiffness.md
      - Batched analysis: reference/batch.md
      - Loads: reference/loads.md
      - Modes and dynamics: reference/modes.md
      - Design synthesis: reference/synthesis.md
      - Errors: reference/errors.md
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            members_order: source
