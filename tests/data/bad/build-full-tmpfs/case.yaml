what: "the output file system (a 64 KB tmpfs) fills up while the bundle is written"
command: ["{deroa}", "map", "build", "{samples}/andorra/region.yaml", "--out", "{out}"]
exit: 1
stderr: ["{out}", "No space left on device"]
setup:
  tmpfs_kb: 64
