what: "the .plan file cannot be written: the file size limit (RLIMIT_FSIZE) is 2 KB"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["{out}", "uav-1.plan", "File too large"]
setup:
  previous_output: true
  file_size_limit_kb: 2
