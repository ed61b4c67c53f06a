# The documentation site: `mkdocs build --strict` (tests/unit/test_docs.py builds it in every run of the suite).
site_name: bt_pour
site_description: Behaviour-tree task engine for safe, language-guided pouring with a UFactory 850
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - search.highlight
    - content.code.copy
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.snippets:
      base_path: [.]
      check_paths: true
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            docstring_style: google
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Using it:
      - Running a task: running.md
      - Python API: python-api.md
      - The offline resolver: resolver.md
      - Open and local language models: language-models.md
      - Backends: backends.md
      - Perception: perception.md
      - The MCP server: mcp-server.md
      - Security and reliability: security.md
  - Evaluation:
      - How trials are run: evaluation.md
      - Results: results.md
      - Benchmarks: benchmarks.md
  - Design:
      - Architecture: architecture.md
      - History:
          - Physics backend: history/physics-backend.md
          - Perception: history/perception.md
          - Offline resolver: history/offline-resolver.md
          - Planner speed: history/planner-speed.md
          - Security hardening: history/security.md
          - Test suite speed: history/test-suite.md
          - Issues 22-27: history/issues-22-27.md
          - Issues 23-24, round 2: history/issues-23-24-round-2.md
  - API reference:
      - reference/index.md
      - Engine: reference/engine.md
      - Failures: reference/failures.md
      - Backends: reference/backends.md
      - Planner: reference/planner.md
      - Tool runtime: reference/runtime.md
      - Verifier: reference/verifier.md
      - Scenes: reference/scene.md
      - Robot: reference/robot.md
      - Motion: reference/motion.md
      - Task state: reference/task.md
  - Changelog: changelog.md
