# openapi-python-client's configuration for dmhub_api (`make python-client`; see generate.py).
project_name_override: dmhub-api
package_name_override: dmhub_api
# The HDF5 upload of …/dynamics/coupled-response/hdf5 is a raw binary body like application/octet-stream;
# without this the generator skips the endpoint (and warns).
content_type_overrides:
  application/x-hdf5: application/octet-stream
# --isolated: the same output wherever it is generated (no ruff.toml of a parent folder applies).
post_hooks:
  - "ruff check --isolated --no-cache --fix-only ."
  - "ruff format --isolated --no-cache ."
