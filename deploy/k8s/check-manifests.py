#!/usr/bin/python3
"""Offline review of the Kubernetes manifests, as CI runs it.

Renders each overlay with `kubectl kustomize` (no cluster needed), then
checks what it renders: the objects a deployment needs, the "restricted"
Pod Security Standard's fields, probes, shutdown timing, a pinned image,
requests and limits consistent with the server's own memory budget and
size caps, and the fields each kind requires (a small schema: required
keys and their types for the kinds used here). Exits 1 listing every
problem; prints one line per overlay when all is well.

  /usr/bin/python3 deploy/k8s/check-manifests.py [KUBECTL]

Each run also proves the checks can fail: a few deliberately broken copies
of the prod-tls rendering must each be caught.
"""
import copy
import os
import re
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
OVERLAYS = ["dev", "prod-tls"]
REQUIRED_KINDS = {
    ("apps/v1", "Deployment"),
    ("v1", "Service"),
    ("policy/v1", "PodDisruptionBudget"),
    ("autoscaling/v2", "HorizontalPodAutoscaler"),
    ("networking.k8s.io/v1", "NetworkPolicy"),
}
# The server's own figures (server/memory_budget.h, RidgelineServer::Drain).
BYTES_PER_FACE, BYTES_PER_VERTEX = 400, 100
STOP_SECONDS = 3
# Required keys (dotted paths) and their types, per kind.
SCHEMA = {
    "Deployment": {"metadata.name": str, "spec.selector.matchLabels": dict,
                   "spec.template.metadata.labels": dict,
                   "spec.template.spec.containers": list},
    "Service": {"metadata.name": str, "spec.ports": list, "spec.selector": dict},
    "PodDisruptionBudget": {"metadata.name": str,
                            "spec.selector.matchLabels": dict},
    "HorizontalPodAutoscaler": {"metadata.name": str,
                                "spec.scaleTargetRef.name": str,
                                "spec.maxReplicas": int, "spec.metrics": list},
    "NetworkPolicy": {"metadata.name": str, "spec.podSelector": dict,
                      "spec.policyTypes": list},
}
QUANTITY = {"": 1, "k": 1e3, "M": 1e6, "G": 1e9, "T": 1e12, "Ki": 2**10,
            "Mi": 2**20, "Gi": 2**30, "Ti": 2**40, "m": 1e-3}


def quantity(text):
    m = re.fullmatch(r"([0-9.]+)([A-Za-z]*)", str(text))
    if not m or m.group(2) not in QUANTITY:
        raise ValueError(f"not a quantity: {text!r}")
    return float(m.group(1)) * QUANTITY[m.group(2)]


def seconds(text):
    m = re.fullmatch(r"([0-9.]+)(ms|s|m|h)", text)
    if not m:
        raise ValueError(f"not a duration: {text!r}")
    return float(m.group(1)) * {"ms": 1e-3, "s": 1, "m": 60, "h": 3600}[m.group(2)]


def get(obj, path):
    for key in path.split("."):
        if not isinstance(obj, dict) or key not in obj:
            return None
        obj = obj[key]
    return obj


def check_schema(doc, problems):
    for path, kind in SCHEMA.get(doc.get("kind"), {}).items():
        value = get(doc, path)
        if not isinstance(value, kind):
            problems.append(f"{doc['kind']}: {path} missing or not {kind.__name__}")


def check_security(pod, problems):
    psc = pod.get("securityContext", {})
    for key in ("hostNetwork", "hostPID", "hostIPC"):
        if pod.get(key):
            problems.append(f"pod: {key} is set")
    for volume in pod.get("volumes", []):
        if "hostPath" in volume:
            problems.append(f"pod: hostPath volume {volume['name']}")
    for c in pod["containers"]:
        sc = c.get("securityContext", {})
        name = f"container {c['name']}"
        if sc.get("allowPrivilegeEscalation") is not False:
            problems.append(f"{name}: allowPrivilegeEscalation must be false")
        if sc.get("privileged"):
            problems.append(f"{name}: privileged")
        if sc.get("readOnlyRootFilesystem") is not True:
            problems.append(f"{name}: readOnlyRootFilesystem must be true")
        if "ALL" not in (get(sc, "capabilities.drop") or []):
            problems.append(f"{name}: capabilities must drop ALL")
        if get(sc, "capabilities.add"):
            problems.append(f"{name}: adds capabilities")
        if not (sc.get("runAsNonRoot") or psc.get("runAsNonRoot")):
            problems.append(f"{name}: runAsNonRoot must be true")
        if (sc.get("runAsUser", psc.get("runAsUser")) or 0) == 0:
            problems.append(f"{name}: runs as uid 0")
        seccomp = get(sc, "seccompProfile.type") or get(psc, "seccompProfile.type")
        if seccomp not in ("RuntimeDefault", "Localhost"):
            problems.append(f"{name}: seccompProfile must be RuntimeDefault")


def env_of(container):
    return {e["name"]: e.get("value") for e in container.get("env", [])}


def check_server(pod, problems):
    c = next(c for c in pod["containers"] if c["name"] == "ridgeline")
    env = env_of(c)
    image = c["image"]
    if "@sha256:" not in image and (":" not in image or image.endswith(":latest")):
        problems.append(f"image {image!r} is not pinned to a tag or digest")
    health = int(env.get("RIDGELINE_HEALTH_PORT", "-1"))
    for probe in ("startupProbe", "readinessProbe", "livenessProbe"):
        port = get(c, f"{probe}.grpc.port")
        if port is None:
            problems.append(f"{probe}: not a native gRPC probe")
        elif port != health:
            problems.append(f"{probe}: port {port} is not RIDGELINE_HEALTH_PORT {health}")
    pre_stop = get(c, "lifecycle.preStop.exec.command") or []
    sleep = float(pre_stop[-1]) if pre_stop[:1] == ["/bin/sleep"] else None
    if sleep is None:
        problems.append("preStop: no sleep, so endpoints may still send during the drain")
    grace = seconds(env.get("RIDGELINE_DRAIN_GRACE", "20s"))
    termination = pod.get("terminationGracePeriodSeconds", 30)
    if termination < (sleep or 0) + grace + STOP_SECONDS:
        problems.append(f"terminationGracePeriodSeconds {termination} < preStop "
                        f"{sleep} + drain grace {grace} + {STOP_SECONDS}")
    check_sizing(c, env, problems)


def check_sizing(c, env, problems):
    limits = get(c, "resources.limits") or {}
    requests = get(c, "resources.requests") or {}
    for key in ("cpu", "memory"):
        if key not in limits or key not in requests:
            problems.append(f"resources: {key} request and limit are both needed")
            return
    memory = quantity(limits["memory"])
    budget = quantity(env.get("RIDGELINE_MEMORY_BUDGET", "0")) or memory * 0.75
    if budget > memory * 0.8:
        problems.append(f"memory budget {budget:.0f} leaves too little of the "
                        f"{memory:.0f}-byte limit to the process")
    largest = (int(env.get("RIDGELINE_MAX_FACES", "40000000")) * BYTES_PER_FACE +
               int(env.get("RIDGELINE_MAX_VERTICES", "20000000")) * BYTES_PER_VERTEX +
               int(env.get("RIDGELINE_MAX_UPLOAD_BYTES", str(256 << 20))))
    if largest > budget:
        problems.append(f"the largest request accepted needs {largest:.0f} bytes, "
                        f"more than the {budget:.0f}-byte memory budget")
    workers = int(env.get("RIDGELINE_WORKERS", "0"))
    if workers > quantity(limits["cpu"]):
        problems.append(f"{workers} workers on a {limits['cpu']}-CPU limit")


def check_overlay(name, docs):
    problems = []
    kinds = {(d["apiVersion"], d["kind"]) for d in docs}
    for missing in sorted(REQUIRED_KINDS - kinds):
        problems.append(f"no {missing[1]} ({missing[0]})")
    for d in docs:
        check_schema(d, problems)
    by_kind = {d["kind"]: d for d in docs}
    deployment = by_kind.get("Deployment")
    if deployment:
        pod = deployment["spec"]["template"]["spec"]
        labels = deployment["spec"]["template"]["metadata"]["labels"]
        check_security(pod, problems)
        check_server(pod, problems)
        selectors = {
            "Service": get(by_kind.get("Service", {}), "spec.selector"),
            "PodDisruptionBudget": get(by_kind.get("PodDisruptionBudget", {}),
                                       "spec.selector.matchLabels"),
            "NetworkPolicy": get(by_kind.get("NetworkPolicy", {}),
                                 "spec.podSelector.matchLabels"),
        }
        for kind, selector in selectors.items():
            if not selector or any(labels.get(k) != v for k, v in selector.items()):
                problems.append(f"{kind}: its selector does not select the pods")
        env = env_of(pod["containers"][0])
        if name == "prod-tls" and not env.get("RIDGELINE_TLS_CERT"):
            problems.append("prod-tls: TLS is not configured")
        if name == "prod-tls" and not env.get("RIDGELINE_TOKEN_FILE"):
            problems.append("prod-tls: no bearer token")
    service = by_kind.get("Service", {})
    if get(service, "spec.clusterIP") != "None":
        problems.append("Service: not headless (clusterIP: None)")
    if not any(p.get("appProtocol") == "grpc" for p in get(service, "spec.ports") or []):
        problems.append("Service: no port with appProtocol: grpc")
    hpa = by_kind.get("HorizontalPodAutoscaler", {})
    if not any(get(m, "resource.name") == "cpu" for m in get(hpa, "spec.metrics") or []):
        problems.append("HorizontalPodAutoscaler: does not scale on CPU")
    if get(hpa, "spec.scaleTargetRef.name") != get(deployment or {}, "metadata.name"):
        problems.append("HorizontalPodAutoscaler: does not target the Deployment")
    return problems


def container(docs):
    d = next(d for d in docs if d["kind"] == "Deployment")
    return d["spec"]["template"]["spec"]["containers"][0]


def set_env(docs, name, value):
    for e in container(docs)["env"]:
        if e["name"] == name:
            e["value"] = value


# (what is broken, how) pairs; each must give at least one problem.
BREAKAGES = [
    ("writable root", lambda d: container(d)["securityContext"].pop("readOnlyRootFilesystem")),
    ("root user", lambda d: next(x for x in d if x["kind"] == "Deployment")["spec"]
     ["template"]["spec"]["securityContext"].update(runAsUser=0)),
    ("latest tag", lambda d: container(d).update(image="ridgeline:latest")),
    ("plain TCP probe", lambda d: container(d).update(livenessProbe={"tcpSocket": {"port": 50052}})),
    ("no PDB", lambda d: d.remove(next(x for x in d if x["kind"] == "PodDisruptionBudget"))),
    ("budget over the limit", lambda d: set_env(d, "RIDGELINE_MEMORY_BUDGET", "4Gi")),
    ("caps over the budget", lambda d: set_env(d, "RIDGELINE_MAX_FACES", "40000000")),
    ("short grace", lambda d: set_env(d, "RIDGELINE_DRAIN_GRACE", "60s")),
    ("ClusterIP service", lambda d: next(x for x in d if x["kind"] == "Service")
     ["spec"].update(clusterIP="10.0.0.1")),
]


def self_test(docs):
    missed = []
    for what, breakage in BREAKAGES:
        broken = copy.deepcopy(docs)
        breakage(broken)
        if not check_overlay("prod-tls", broken):
            missed.append(what)
    return missed


def check_compose():
    """compose.yaml publishes on loopback unless RIDGELINE_BIND says otherwise."""
    problems = []
    path = os.path.join(HERE, "..", "compose.yaml")
    with open(path) as f:
        service = yaml.safe_load(f)["services"]["ridgeline"]
    for port in service.get("ports", []):
        host = str(port).rsplit(":", 2)[0] if str(port).count(":") >= 2 else ""
        if host not in ("127.0.0.1", "${RIDGELINE_BIND:-127.0.0.1}"):
            problems.append(f"compose.yaml: port {port} is not bound to loopback")
    with open(os.path.join(HERE, "..", "compose.tls.yaml")) as f:
        tls = yaml.safe_load(f)["services"]["ridgeline"]["environment"]
    for key in ("RIDGELINE_TLS_CERT", "RIDGELINE_TLS_KEY", "RIDGELINE_TOKEN_FILE"):
        if key not in tls:
            problems.append(f"compose.tls.yaml: no {key}")
    return problems


def main():
    kubectl = sys.argv[1] if len(sys.argv) > 1 else "kubectl"
    compose = check_compose()
    for p in compose:
        print(p)
    failed = bool(compose)
    if not compose:
        print("compose: ports on loopback; TLS and token in compose.tls.yaml")
    for name in OVERLAYS:
        rendered = subprocess.run(
            [kubectl, "kustomize", os.path.join(HERE, "overlays", name)],
            check=True, capture_output=True, text=True).stdout
        docs = [d for d in yaml.safe_load_all(rendered) if d]
        problems = check_overlay(name, docs)
        for p in problems:
            print(f"{name}: {p}")
        failed |= bool(problems)
        if not problems:
            print(f"{name}: {len(docs)} objects pass "
                  f"({', '.join(sorted(d['kind'] for d in docs))})")
        if name == "prod-tls":
            missed = self_test(docs)
            for what in missed:
                print(f"self-test: a manifest with {what} passed the checks")
            failed |= bool(missed)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
