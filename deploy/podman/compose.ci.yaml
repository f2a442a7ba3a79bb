# Overrides deploy/compose.yaml on this machine (no registry): the image
# localhost/hexswarm:latest is built by compose-smoke.sh FROM the scratch CI
# image with the binaries in /usr/local/bin and the container QoS dir in
# /usr/local/share/hexswarm/qos_container; the host's library and binary
# folders are bind-mounted read-only (not all of /usr, which would hide
# /usr/local).
services:
  world: {volumes: [/usr/lib:/usr/lib:ro, /usr/lib64:/usr/lib64:ro, /usr/bin:/usr/bin:ro]}
  a0: {volumes: [/usr/lib:/usr/lib:ro, /usr/lib64:/usr/lib64:ro, /usr/bin:/usr/bin:ro]}
  a1: {volumes: [/usr/lib:/usr/lib:ro, /usr/lib64:/usr/lib64:ro, /usr/bin:/usr/bin:ro]}
  a2: {volumes: [/usr/lib:/usr/lib:ro, /usr/lib64:/usr/lib64:ro, /usr/bin:/usr/bin:ro]}
  a3: {volumes: [/usr/lib:/usr/lib:ro, /usr/lib64:/usr/lib64:ro, /usr/bin:/usr/bin:ro]}
