# Configuration of openapi-python-client for tests/clients/generated_client.sh: the package's name
# only. The spec needs no content-type overrides: KML, SVG and zip responses also list
# application/octet-stream (what `Accept: application/octet-stream` gets), which the generator reads
# as bytes; generated_client.sh also generates once without this file and fails on any warning.
project_name_override: uavplan-client
package_name_override: uavplan_client
