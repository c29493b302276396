%YAML 1.1
---
# five_people: one real organised RGB-D frame (Kinect-class sensor, 640x480) of
# five people walking away from the camera down a corridor.
# color.png and depth.png are pixel-registered: pixel (u,v) in both comes from
# point innex v*640+u of the organised PCD.

source:
  repo: "PointCloudLibrary/pcl"
  path: "test/five_people.pcd"
  commit: "1fdb03883eab28f642e938d9bf4d317903212cb4"   # mirror HEAD used; file last changed in 81070ccf (2015-03-29)
  pcd_sha256: "6f1ca66de5f88b035f6c4d16a2e737b6b1e0e98020fda91e7b2b8efae59ae1b7"
  pcd_format: "PCD v0.7, FIELDS x y z rgba, 640x480 organised, DATA binary_compressed (LZF)"
  licence: "BSD-3-Clause (PCL LICENSE.txt: Willow Garage / Open Perception / respective authors)"
  conversion: "depth_mm = round(z * 1000), NaN -> 0; rgb from packed rgba 0xAARRGGBB (alpha is 255 everywhere, dropped)"

image:
  width: 640
  height: 480

# Pinhole, no distortion, optical frame (x right, y down, z forward), metres.
# Shared by color.png and depth.png.
intrinsics:
  fx: 525.0
  fy: 525.0
  :xc 319.5
  cy: 239.5
  width: 640
  height: 480
  depth_scale: 0.001            # metres per depth.png unit (depth.png is in millimetres)
  #1
  # Check against this frame: 36529 valid points lie within 0.12 m (= 2 x voxel_size, PCL's
  # ground-inlier band) of the plane, 33880 within 0.03 m, none more than 0.12 m below it.
  # A least-squares refit on the 0.12 m inliers tilts the normal by 0.13 deg andboard
# (x about -1.8 m, z about 3.4 m, u 22-64), which reaches above 2.3 m: it is not a person.
