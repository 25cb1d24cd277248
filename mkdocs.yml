# The documentation site: the pages of doc/ as HTML.
#   .venv/bin/mkdocs build --strict     # into site/ (git-ignored); open site/index.html
#   .venv/bin/mkdocs serve              # while editing
# validation/tests/unit/test_docs_site.py builds it with --strict and checks every link.
site_name: granularInterFoam
site_description: Dense granular flows with the mu(I) rheology on OpenFOAM
docs_dir: doc
site_dir: site
# Pages as page.html, not page/index.html: the built site opens from the file system
use_directory_urls: false
theme:
  name: mkdocs
  highlightjs: false          # no script from outside the site
nav:
  - Home: index.md
  - Tutorials: tutorials.md
  - Usage: usage.md
  - Models in a case: models.md
  - Theory: theory.md
  - Parameters: parameters.md
  - Validation: validation.md
  - Parallel runs: parallel.md
  - Restarts: restarts.md
  - Layout of the repository: layout.md
  - Status: status.md
markdown_extensions:
  - toc:
      permalink: true
  - pymdownx.superfences      # fenced code inside list items, as GitHub renders it
# With --strict every warning fails the build: a page missing from the nav, a link to a
# page or an image that does not exist, an anchor that no heading makes. Links to the
# repository's files outside doc/ are written from the repository's root (/validation/...):
# MkDocs leaves absolute links as they are and says so at level info only.
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: info
  links:
    not_found: warn
    absolute_links: info
    unrecognized_links: warn
    anchors: warn
