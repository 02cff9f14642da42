# Configuration of openapi-python-client for tests/clients/generated_client.sh.
# The generator reads only JSON, text/* and application/octet-stream responses; KML and SVG are XML
# text, so it is told to treat them as text, and sorties.zip as bytes (otherwise it warns and leaves
# those responses out).
# This is a limit of the generator, not of openapi/openapi.json, which names the real media types.
project_name_override: uavplan-client
package_name_override: uavplan_client
content_type_overrides:
  application/vnd.google-earth.kml+xml: text/plain
  image/svg+xml: text/plain
  application/zip: application/octet-stream
