site_name: ringwing
site_description: Six-degree-of-freedom flight of spinning ring wings (the X-Zylo and its relatives)
repo_name: ringwing
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  hooks/
  *.py
theme:
  name: material
  # the system's fonts: a page loads nothing from another host
  font: false
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            heading_level: 2
            members_order: source
            show_signature_annotations: false
            separate_signature: true
            merge_init_into_class: true
            show_if_no_docstring: true
            # a registry (PARAMETERS, RANGES) printed whole would fill pages; the docstrings say what each holds
            show_attribute_values: false
            filters: public
hooks:
  - docs/hooks/gallery.py
  - docs/hooks/sphinx_roles.py
nav:
  - Home: index.md
  - Tutorials:
      - tutorials/index.md
      - Your first flight: tutorials/first_flight.md
      - Uncertainty: tutorials/uncertainty.md
      - From a video to a comparison: tutorials/video_to_comparison.md
      - Fitting and calibration: tutorials/fitting_calibration.md
      - A geometry study: tutorials/geometry_study.md
      - Discs and wind: tutorials/discs_and_wind.md
  - Gallery: gallery/index.md
  - User guide:
      - The flight model: physics.md
      - Validity and errors: validity.md
      - Aerodynamic models: aero.md
      - The ring solver: solver.md
      - Flying discs: discs.md
      - Studies: studies.md
      - Running large studies: execution.md
      - Figures: figures.md
      - Experiment: experiment.md
      - Video tracking: video.md
      - Cameras: cameras.md
      - The explorer: app.md
      - Using ringwing: usage.md
      - Command line: cli.md
      - Architecture: architecture.md
      - Performance: performance.md
  - API reference:
      - reference/index.md
      - ringwing: reference/ringwing.md
      - ringwing.aero: reference/aero.md
      - ringwing.aero.solver: reference/aero_solver.md
      - ringwing.analysis: reference/analysis.md
      - ringwing.experiment: reference/experiment.md
      - ringwing.experiment.camera: reference/experiment_camera.md
      - ringwing.experiment.video: reference/experiment_video.md
      - ringwing.plotting: reference/plotting.md
      - ringwing.results: reference/results.md
      - ringwing.parameters: reference/parameters.md
      - ringwing.errors: reference/errors.md
      - ringwing.validity: reference/validity.md
      - ringwing.core: reference/core.md
      - ringwing.app and ringwing.cli: reference/app_cli.md
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
