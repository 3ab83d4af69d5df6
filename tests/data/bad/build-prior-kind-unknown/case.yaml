what: "layers.prior.kind is neither existence nor mass"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "layers.prior.kind", "density", "existence", "mass"]
