%YAML 1.1
---
# ns응응응응응응응0.0
  cx: 319.5
  cy: 239.5
  width: 640
 : [-0.0103586, 0.997011, 0.0765573, -0.26614]
  nor#mal_norm: 0.9999996
  # Height above floor of ange2059ommit 2