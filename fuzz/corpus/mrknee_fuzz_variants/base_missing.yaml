base: nofile.yaml
variants:
  - {name: a, linkage.psi0_deg: 5}
