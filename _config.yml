# Jupyter Book 1 configuration. The book is built from the committed, executed notebooks in
# book/chapters (execution off); `suspension book` executes them first with papermill.
title: "Off-road motorcycle suspensions: van Vliet (1983), reproduced"
author: suspension_lib contributors
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "runs/*", "notebooks/*", "tests/*", "benchmarks/*", "data/*", "suspension_lib/*", ".pytest_cache/*", ".hypothesis/*", ".ruff_cache/*", "*.egg-info/*", "**.ipynb_checkpoints", "README.md", "book/_ext/*"]

execute:
  execute_notebooks: "off"

html:
  favicon: book/_static/favicon.png
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  extra_footer: ""
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: ""
  binderhub_url: ""
  colab_url: ""
  thebe: false

parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath
    - colon_fence
    - deflist

sphinx:
  local_extensions:
    # Sphinx 7.4 emits some inline scripts twice (console SyntaxError); see the module.
    sphinx_js_dedupe: book/_ext
    # Sphinx 7.4 copies every document's whole contents for each page's sidebar; see the module.
    sphinx_toctree_titles: book/_ext
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
    - sphinx.ext.viewcode
    - sphinx-mathjax-offline
  config:
    html_theme_options:
      navigation_with_keys: false
      use_download_button: false
      use_fullscreen_button: false
    autodoc_typehints: description
    autodoc_member_order: bysource
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    nb_merge_streams: true
    suppress_warnings: ["mystnb.unknown_mime_type"]
    html_show_sourcelink: false
    # Verdict colours and the scorecard's tables (book/_static/scorecard.css).
    html_static_path: ["book/_static"]
    html_css_files: ["scorecard.css"]
    html_context:
      # pydata-sphinx-theme: without it a first visit (empty localStorage) logs the console
      # error "Got invalid theme mode: . Resetting to auto."
      default_mode: auto
