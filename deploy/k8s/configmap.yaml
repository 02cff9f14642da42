# Settings of every replica (environment variables, config/default.toml names them all).
# kubectl apply -f deploy/k8s/   (namespace: yours; the image name: deployment.yaml)
apiVersion: v1
kind: ConfigMap
metadata:
  name: uavplan
  labels:
    app.kubernetes.io/name: uavplan
data:
  UAVPLAN_BIND: "0.0.0.0:8080"
  UAVPLAN_STORE: "postgres"          # stateless replicas; UAVPLAN_DATABASE_URL is in the Secret
  UAVPLAN_AUTH: "api_key"            # keys: UAVPLAN_API_KEYS in the Secret
  UAVPLAN_WORKERS: "2"               # = the CPU request of deployment.yaml
  UAVPLAN_QUEUE_CAPACITY: "256"      # queued jobs in the whole cluster
  UAVPLAN_JOB_TIMEOUT_S: "60"
  UAVPLAN_LEASE_S: "10"              # a lost pod's jobs run elsewhere ~10 s after its last heartbeat
  UAVPLAN_DATABASE_POOL_SIZE: "8"    # connections per pod (+1 for LISTEN): 3 pods need 27
  # deployment.yaml's terminationGracePeriodSeconds is derived from this (preStop 5 s + this + 5 s
  # to hand the stopped jobs back + 5 s): change both together (tests/containers/k8s.sh checks it).
  UAVPLAN_SHUTDOWN_GRACE_S: "20"
  UAVPLAN_LOG_FORMAT: "json"
