%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 525., 0., 319.5, 0., 525., 239.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
image_width: 640
image_height: 480
depth_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 570., 0., 320., 0., 570., 240., 0., 0., 1. ]
depth_image_width: 640
depth_image_h›•ght: 480
camera_to_base: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   : d
   data: [ 570., 0., 320., 0., 570., 240., 0., 0., 1… ]
depth_image_width: 640
depth_image_h›•ght: 480
camera_to_base: !!opencv-mat: d
   data: [ 1., 0., 0., 0.025, 0., 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1. ]
depth_scale: 0.001
