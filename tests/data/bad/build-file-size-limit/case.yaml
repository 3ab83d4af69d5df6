what: "layers.tif cannot be written: the file size limit (RLIMIT_FSIZE, as on a full disk) is 32 KB"
command: ["{deroa}", "map", "build", "{samples}/andorra/region.yaml", "--out", "{out}"]
exit: 1
stderr: ["{out}", "layers.tif", "File too large"]
setup:
  previous_output: true
  file_size_limit_kb: 32
