# Node drains take one pod at a time; its running jobs finish or go back to the queue (SIGTERM).
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: uavplan
  labels:
    app.kubernetes.io/name: uavplan
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: uavplan
