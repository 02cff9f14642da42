# Configuration of openapi-python-client for clients/python/regenerate.sh (the generator and ruff
# are pinned in generator-requirements.txt). The spec needs no content-type overrides (KML, SVG and
# zip responses also list application/octet-stream, read as bytes). The post hooks are the
# generator's own for `--meta none`, made independent of any ruff configuration around the output
# (--isolated, no cache), so the same spec gives the same files on every machine.
project_name_override: uavplan-client
package_name_override: uavplan_client
post_hooks:
  - "ruff check . --isolated --no-cache --line-length 120 --fix-only --extend-select=I"
  - "ruff format . --isolated --no-cache --line-length 120"
