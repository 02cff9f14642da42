# The database URL and the API keys. These values are placeholders: make the real Secret with
#   kubectl create secret generic uavplan \
#     --from-literal=UAVPLAN_DATABASE_URL='postgres://uavplan:PASSWORD@HOST:5432/uavplan' \
#     --from-literal=UAVPLAN_API_KEYS='farm-a:KEY,farm-b:KEY'      # `uavplan keygen` makes keys
# (or from your secret store), and do not apply this file over it.
apiVersion: v1
kind: Secret
metadata:
  name: uavplan
  labels:
    app.kubernetes.io/name: uavplan
type: Opaque
stringData:
  UAVPLAN_DATABASE_URL: "postgres://uavplan:change-me@postgres:5432/uavplan"
  UAVPLAN_API_KEYS: "farm-a:change-me-to-a-key-from-uavplan-keygen"
