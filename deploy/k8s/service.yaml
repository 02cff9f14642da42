# Any pod answers any request, event streams included: no session affinity.
apiVersion: v1
kind: Service
metadata:
  name: uavplan
  labels:
    app.kubernetes.io/name: uavplan
spec:
  selector:
    app.kubernetes.io/name: uavplan
  ports:
    - name: http
      port: 80
      targetPort: http
