site_name: parastiff
site_description: Elastostatic stiffness of US/UPS parallel manipulators from their robot models
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  hooks/
theme:
  name: material
  features:
    - navigation.sections
nav:
  - Home: index.md
  - Guide: guide.md
  - Examples:
      - examples.md
      - A first look: examples/notebooks/first_look.ipynb
      - The paper's tables: examples/notebooks/paper_tables.ipynb
      - Your own robot: examples/notebooks/your_own_robot.ipynb
      - Legs as built: examples/notebooks/legs_as_built.ipynb
      - Loads and buckling: examples/notebooks/loads_and_buckling.ipynb
      - Modes and dynamics: examples/notebooks/modes_and_dynamics.ipynb
      - A workspace map: examples/notebooks/workspace_map.ipynb
      - A design study: examples/notebooks/design_study.ipynb
      - FE validation: examples/notebooks/fe_validation.ipynb
      - The batch at scale: examples/notebooks/batch_at_scale.ipynb
      - A Dask sweep: examples/notebooks/dask_sweep.ipynb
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
hooks:
  - docs/hooks/examples.py
plugins:
  - search
  - mkdocs-jupyter:
      include: ["examples/notebooks/*.ipynb"]
      execute: false
      include_source: true
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            members_order: source
