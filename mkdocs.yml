# The documentation site: ./braver docs builds it into build/site (./braver docs --serve serves
# it on 127.0.0.1:8000). docs/reference/commands.md is generated from the program's own --help
# (scripts/gen-cli-docs) before every build and is not in git. The ctest test docs_build runs
# `mkdocs build --strict` (a broken link or a missing page fails).
site_name: braver
site_description: Proprioceptive disturbance estimation and whole-body control for the BRAVER point-foot biped, in simulation
docs_dir: docs
site_dir: build/site
use_directory_urls: false        # the built site opens from file:// too
theme:
  name: material
  font: false                    # no remote fonts: the site works offline
  features:
    - navigation.sections
    - navigation.top
    - content.code.annotate
extra_css:
  - stylesheets/extra.css
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]           # CHANGELOG.md at the repository root (docs/changelog.md)
      check_paths: true          # a missing snippet fails the build
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Commands:
      - Guide: commands/index.md
      - Logs, summaries and model JSON: commands/outputs.md
      - Reference (generated): reference/commands.md
  - Framework tutorial: framework.md
  - The paper as built:
      - The controller (Sec. III): paper/controller.md
      - The estimator (Sec. II): paper/estimator.md
      - Frames, units and conventions: paper/conventions.md
      - Assumptions about BRAVER: paper/braver.md
  - Reproducing the paper: reproduce.md
  - Beyond the paper (low-lag): lowlag.md
  - Engines: engines.md
  - Sweeps and clusters: sweeps.md
  - Robustness: robustness.md
  - The replay page: replay.md
  - Python: python.md
  - Performance: performance.md
  - Hardening: hardening.md
  - Layout: layout.md
  - Extending:
      - Overview: extending/index.md
      - Add an estimator: extending/estimator.md
      - Add an experiment: extending/experiment.md
      - Add a command: extending/command.md
  - Results:
      - About the results: results/index.md
      - Reproduce summary: results/reproduce.md
      - Robustness matrix: results/robustness.md
      - Push-recovery map: results/push-map.md
      - Low-lag estimator: results/lowlag.md
      - Walking speed and turning: results/walk-speed.md
      - Engines: results/engines.md
      - Sweeps: results/sweeps.md
      - Performance: results/performance.md
      - Hardening and CI: results/hardening.md
      - Real time: results/realtime.md
      - Replay page: results/replay.md
      - Python: results/python.md
      - Build and start-up: results/build.md
  - Changelog: changelog.md
