# Three stateless replicas on PostgreSQL (docs/deploy.md, "Kubernetes notes"). Build and push the
# image (docker/README.md) and put its name below.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: uavplan
  labels:
    app.kubernetes.io/name: uavplan
spec:
  replicas: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: uavplan
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0              # a new pod is ready before an old one drains
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: uavplan
    spec:
      # preStop (5 s) + shutdown_grace_s (20 s, configmap.yaml) + 5 s for the jobs the grace cut off
      # to go back to the queue + 5 s margin. Past it the kubelet SIGKILLs, and those jobs wait for
      # their lease (lease_s) instead.
      terminationGracePeriodSeconds: 35
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: uavplan
      containers:
        - name: uavplan
          image: uavplan:latest        # your registry's name for the image of docker/Dockerfile
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          ports:
            - name: http
              containerPort: 8080
          envFrom:
            - configMapRef:
                name: uavplan
            - secretRef:
                name: uavplan
          readinessProbe:              # 503 while draining or while the database does not answer
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 5          # /readyz waits up to 4 s for the database
            failureThreshold: 2
          livenessProbe:               # stays 200 while the database is down: no restart for that
            httpGet:
              path: /livez
              port: http
            initialDelaySeconds: 5
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            preStop:                   # endpoints drop the pod before it stops accepting
              exec:
                command: ["sleep", "5"]
          resources:
            requests:
              cpu: "2"                 # = UAVPLAN_WORKERS: planning is CPU-bound
              memory: 256Mi            # a replica planning uses ~15 MB; stored DEMs (4 parsed cached) more
            limits:
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 64Mi
