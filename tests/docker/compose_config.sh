# docker-compose.yml: valid for `docker-compose config -q`, and its resolved settings are the
# documented ones (two services, the two-host profile, each side's peer the other's fixed
# address, the default scenario, results in the mounted results/compose/, domain and profile
# from the environment). Skipped (exit 77) when docker-compose is not installed.
set -euo pipefail
SOURCE=$(cd "$1" && pwd)
if ! command -v docker-compose > /dev/null; then
  echo "SKIP: docker-compose is not installed (apt-get install docker-compose; scripts/install-deps lists it)"
  exit 77
fi
if ! python3 -c 'import yaml' 2> /dev/null; then
  echo "SKIP: python3-yaml is missing (docker-compose normally brings it)"
  exit 77
fi
cd "$SOURCE"
# The defaults of the file, whatever this shell has set.
unset MAPCOMM_DDS_DOMAIN MAPCOMM_DDS_PROFILE MAPCOMM_DDS_PEERS MAPCOMM_SCENARIO MAPCOMM_FRAMEWORK MAPCOMM_SEED \
      MAPCOMM_SUBNET MAPCOMM_ACTOR_IP MAPCOMM_SENSOR_IP MAPCOMM_IMAGE MAPCOMM_HANDSHAKE_TIMEOUT
export HOME=${HOME:-/tmp}
timeout 60 docker-compose -f docker-compose.yml config -q || { echo "FAIL: docker-compose config -q rejects docker-compose.yml" >&2; exit 1; }
timeout 60 docker-compose -f docker-compose.yml config > "${TMPDIR:-/tmp}/mapcomm-compose-defaults.$$.yml"
MAPCOMM_DDS_DOMAIN=7 MAPCOMM_DDS_PROFILE=config/dds/loopback.xml \
  timeout 60 docker-compose -f docker-compose.yml config > "${TMPDIR:-/tmp}/mapcomm-compose-env.$$.yml"
trap 'rm -f "${TMPDIR:-/tmp}"/mapcomm-compose-*.$$.yml' EXIT
python3 - "$SOURCE" "${TMPDIR:-/tmp}/mapcomm-compose-defaults.$$.yml" "${TMPDIR:-/tmp}/mapcomm-compose-env.$$.yml" <<'PY'
import os, sys, yaml
source, defaults_file, env_file = sys.argv[1:]
problems = []
def check(ok, what):
    if not ok:
        problems.append(what)
config = yaml.safe_load(open(defaults_file))
services = config.get("services", {})
check(sorted(services) == ["actor", "sensor"], f"services are {sorted(services)}, expected actor and sensor")
programs = {"actor": "mapcomm-actor", "sensor": "mapcomm-sensor"}
other = {"actor": "sensor", "sensor": "actor"}
for name, service in services.items():
    command = service.get("command", [])
    env = service.get("environment", {})
    check(command[:1] == [programs.get(name)], f"{name}: command runs {command[:1]}")
    check("--scenario=scenarios/mars/scenario.yaml" in command, f"{name}: default scenario is not scenarios/mars/scenario.yaml")
    check(str(env.get("MAPCOMM_DDS_DOMAIN")) == "0", f"{name}: default MAPCOMM_DDS_DOMAIN is {env.get('MAPCOMM_DDS_DOMAIN')}")
    profile = env.get("MAPCOMM_DDS_PROFILE", "")
    check(profile == "config/dds/two-host.xml", f"{name}: default MAPCOMM_DDS_PROFILE is {profile!r}")
    check(os.path.isfile(os.path.join(source, profile)), f"{name}: profile {profile} is not in the source tree")
    check(service.get("working_dir") == "/opt/mapcomm", f"{name}: working_dir is {service.get('working_dir')}")
    check(service.get("build", {}).get("dockerfile") == "docker/Dockerfile", f"{name}: not built from docker/Dockerfile")
    check("shm" not in str(service.get("ipc", "")) and service.get("network_mode") is None,
          f"{name}: shares IPC or the network namespace")
    mine = service.get("networks", {}).get("mapcomm", {}).get("ipv4_address")
    theirs = services.get(other[name], {}).get("networks", {}).get("mapcomm", {}).get("ipv4_address")
    check(mine is not None, f"{name}: no fixed address on network mapcomm")
    check(env.get("MAPCOMM_DDS_PEERS") == theirs, f"{name}: peer {env.get('MAPCOMM_DDS_PEERS')} is not the {other[name]}'s address {theirs}")
    volumes = [str(v) for v in service.get("volumes", [])]
    check(any(os.path.join(source, "results", "compose") + ":/opt/mapcomm/results/compose" in v for v in volumes),
          f"{name}: results/compose is not mounted at /opt/mapcomm/results/compose ({volumes})")
    out = [c for c in command if c.startswith("--out=")]
    check(out and out[0][len("--out="):].startswith("results/compose"), f"{name}: --out is not under results/compose ({out})")
env_config = yaml.safe_load(open(env_file))
for name, service in env_config.get("services", {}).items():
    env = service.get("environment", {})
    check(str(env.get("MAPCOMM_DDS_DOMAIN")) == "7", f"{name}: MAPCOMM_DDS_DOMAIN from the environment is not passed on")
    check(env.get("MAPCOMM_DDS_PROFILE") == "config/dds/loopback.xml", f"{name}: MAPCOMM_DDS_PROFILE from the environment is not passed on")
for p in problems:
    print("FAIL:", p, file=sys.stderr)
sys.exit(1 if problems else 0)
PY
echo "docker-compose.yml: valid ($(docker-compose version --short)), settings as documented"
