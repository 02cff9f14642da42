#!/usr/bin/env bash
# deploy/k8s/: the manifests validated against Kubernetes' JSON schemas, strictly (no unknown
# fields), for the oldest and the newest release the schemas cover here (kubernetes-validate from
# PyPI, pinned: it carries the schemas made from Kubernetes' own OpenAPI documents; no registry
# package provides kubeconform); the numbers that must agree (terminationGracePeriodSeconds,
# preStop, shutdown_grace_s; the probes' paths); then the Deployment run with `podman kube play`
# on host networking with its ConfigMap and Secret, as a smoke test: the pod starts, its probes'
# routes answer, a job submitted with the Secret's API key succeeds (and one without a key is 401),
# and `podman pod stop` stops it with exit 0 (then `podman kube down` removes it).
#
#   bash tests/containers/k8s.sh [BINARY]
#   bash tests/containers/k8s.sh --validate-only      (no podman needed)
set -euo pipefail
cd "$(dirname "$0")/../.."
source tests/containers/lib.sh
VALIDATE=1.37.0
KUBE_VERSIONS=(1.25.0 1.37.0)

echo "-- kubernetes-validate $VALIDATE (PyPI): deploy/k8s/*.yaml against Kubernetes ${KUBE_VERSIONS[*]}, strict"
VENV=$CT_LOG/venv
[[ -x $VENV/bin/python ]] || python3 -m venv "$VENV"
if ! "$VENV/bin/python" -c "import importlib.metadata as m, sys; sys.exit(m.version('kubernetes-validate') != '$VALIDATE')" 2>/dev/null; then
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check "kubernetes-validate==$VALIDATE"
fi
for v in "${KUBE_VERSIONS[@]}"; do
  "$VENV/bin/kubernetes-validate" --strict --quiet -k "$v" deploy/k8s/*.yaml
  echo "Kubernetes $v: $(ls deploy/k8s/*.yaml | wc -l) files valid ($(grep -h '^kind:' deploy/k8s/*.yaml | cut -d' ' -f2 | sort | tr '\n' ' '))"
done
"$VENV/bin/python" - <<'PY'
import yaml
docs = {d["kind"]: d for f in ("configmap", "secret", "deployment", "service", "pdb")
        for d in yaml.safe_load_all(open(f"deploy/k8s/{f}.yaml"))}
pod = docs["Deployment"]["spec"]["template"]["spec"]
c = pod["containers"][0]
grace = float(docs["ConfigMap"]["data"]["UAVPLAN_SHUTDOWN_GRACE_S"])
pre = c["lifecycle"]["preStop"]["exec"]["command"]
assert pre[0] == "sleep", pre
pre_s = float(pre[1])
tgps = pod["terminationGracePeriodSeconds"]
# the kubelet counts the preStop hook in the grace; SIGTERM then gives jobs shutdown_grace_s, and
# the service takes up to 5 s more to hand the stopped ones back (docs/deploy.md)
assert tgps >= pre_s + grace + 5, (tgps, pre_s, grace)
assert c["readinessProbe"]["httpGet"]["path"] == "/readyz"
assert c["livenessProbe"]["httpGet"]["path"] == "/livez"
assert set(docs["Secret"]["stringData"]) == {"UAVPLAN_DATABASE_URL", "UAVPLAN_API_KEYS"}
sel = docs["Deployment"]["spec"]["selector"]["matchLabels"]
assert docs["Service"]["spec"]["selector"] == sel and docs["PodDisruptionBudget"]["spec"]["selector"]["matchLabels"] == sel
assert c["resources"]["requests"]["cpu"] == docs["ConfigMap"]["data"]["UAVPLAN_WORKERS"]
print(f"terminationGracePeriodSeconds {tgps} >= preStop {pre_s:g} s + shutdown_grace_s {grace:g} s + 5 s; "
      f"probes /readyz and /livez; cpu request = workers; Service and PDB select the pods")
PY

[[ ${1:-} == --validate-only ]] && exit 0
ct_setup "${1:-target/release/uavplan}"
echo "-- podman kube play deploy/k8s/deployment.yaml (host networking), its ConfigMap and Secret"
ct_database k8s
read -r port <<<"$(ct_free_ports 1)"
key=$(openssl rand -hex 24 2>/dev/null || python3 -c 'import secrets; print(secrets.token_hex(24))')
play=$(mktemp -d)
ct_track dir "$play"
# The only changes: the names (this run's), the image (this run's), the port (host networking: a
# free one instead of 8080, for the bind and the probes; no `ports:`), one replica instead of 3
# (each would be a pod on this host, on the same port), the Secret's values (this run's database,
# a key), and hostNetwork. Everything else is played as written.
"$VENV/bin/python" - "$play" "$CT_PREFIX" "$CT_IMAGE" "$port" "$CT_DATABASE_URL" "ct:$key" <<'PY'
import base64, json, sys, yaml
out, name, image, port, url, keys = sys.argv[1:]
cm = yaml.safe_load(open("deploy/k8s/configmap.yaml"))
cm["metadata"]["name"] = name
cm["data"]["UAVPLAN_BIND"] = f"127.0.0.1:{port}"
secret = yaml.safe_load(open("deploy/k8s/secret.yaml"))
secret["metadata"]["name"] = name
values = {"UAVPLAN_DATABASE_URL": url, "UAVPLAN_API_KEYS": keys}
assert set(values) == set(secret.pop("stringData"))
# podman 4.3 stores a Secret of the played file as YAML but reads a secretRef as a JSON map of
# base64 values, and fails on its own; so the Secret's values go into a podman secret of that form
json.dump({k: base64.b64encode(v.encode()).decode() for k, v in values.items()}, open(f"{out}/secret.json", "w"))
dep = yaml.safe_load(open("deploy/k8s/deployment.yaml"))
dep["metadata"]["name"] = name
dep["spec"]["replicas"] = 1  # podman plays each replica as a pod on this one host: one port, one pod
pod = dep["spec"]["template"]["spec"]
pod["hostNetwork"] = True
c = pod["containers"][0]
c["image"] = image
for ref in c["envFrom"]:
    (ref.get("configMapRef") or ref.get("secretRef"))["name"] = name
# podman 4.3 turns every containerPort into a port mapping, which host networking refuses: the
# port goes, and the probes name its number instead of "http"
del c["ports"]
for probe in ("readinessProbe", "livenessProbe"):
    c[probe]["httpGet"]["port"] = int(port)
yaml.safe_dump(cm, open(f"{out}/configmap.yaml", "w"))
yaml.safe_dump(dep, open(f"{out}/deployment.yaml", "w"))
PY
t0=$(ct_ms)
# the infra image of the pod, which podman builds at the first play: removed if this run made it
podman image exists localhost/podman-pause:"$(podman version --format '{{.Client.Version}}')"-0 ||
  ct_track image localhost/podman-pause:"$(podman version --format '{{.Client.Version}}')"-0
ct_track secret "$CT_PREFIX"
podman secret create "$CT_PREFIX" "$play/secret.json" >/dev/null
ct_track pod "$CT_PREFIX-pod-0"
ct_track kube "$play/deployment.yaml"
podman kube play --network host --configmap "$play/configmap.yaml" "$play/deployment.yaml" >"$CT_LOG/kube-play.log" 2>&1 ||
  { cat "$CT_LOG/kube-play.log"; exit 1; }
base=http://127.0.0.1:$port
ct_wait_http "$base/readyz" 60
pod=$CT_PREFIX-pod-0
ctr=$(podman ps --filter "pod=$pod" --format '{{.Names}}' | grep -v infra | head -1)
echo "pod $pod ($(podman pod ps --filter "name=$pod" --format '{{.Status}}, {{.NumberOfContainers}} containers')): /readyz and /livez 200 in $(ct_since "$t0")"
[[ $(curl -s -o /dev/null -w '%{http_code}' "$base/livez") == 200 ]]
echo "container $ctr: user $(podman exec "$ctr" id -u), root filesystem $(podman inspect -f '{{if .HostConfig.ReadonlyRootfs}}read-only{{else}}writable{{end}}' "$ctr"), env from the ConfigMap and Secret: $(podman exec "$ctr" sh -c 'echo UAVPLAN_STORE=$UAVPLAN_STORE UAVPLAN_AUTH=$UAVPLAN_AUTH')"
[[ $(podman exec "$ctr" id -u) == 10001 ]]
code=$(curl -s -o /dev/null -w '%{http_code}' -d @examples/scenarios/farm-grid.json "$base/v1/plans")
echo "submit without a key: $code"
[[ $code == 401 ]]
id=$(UAVPLAN_KEY=$key python3 tests/containers/client.py submit "$base" examples/scenarios/farm-grid.json)
echo "submit with the Secret's key: $(UAVPLAN_KEY=$key python3 tests/containers/client.py wait "$base" "$id" finished)"
echo "podman's health check from the livenessProbe: $(podman inspect -f '{{json .Config.Healthcheck.Test}}' "$ctr" 2>/dev/null || echo none); stop timeout $(podman inspect -f '{{.Config.StopTimeout}}' "$ctr") s"
t0=$(ct_ms)
podman pod stop "$pod" >/dev/null 2>>"$CT_LOG/podman.log"
echo "podman pod stop (SIGTERM): exit $(podman inspect -f '{{.State.ExitCode}}' "$ctr") in $(ct_since "$t0")"
[[ $(podman inspect -f '{{.State.ExitCode}}' "$ctr") == 0 ]]
podman kube down "$play/deployment.yaml" >>"$CT_LOG/kube-play.log" 2>&1
echo "k8s: all checks passed"
