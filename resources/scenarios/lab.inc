# The laboratory room shared by the experiments: 9 m × 8 m, brick walls, gravel floor, a door,
# two tables, a cupboard and a coat stand. The robot stands at the origin looking along +x.
floor texture=gravel.png scale=1.5 color=#9a8f80
ceiling height=2.8 color=#e8e8e0
room x0=-2 y0=-4 x1=7 y1=4 height=2.8 thickness=0.15 texture=brick.png scale=1.6 color=#c8a890
door main x=7-0.08 y=-2.2 yaw=0 width=0.9 height=2.05 color=#7a5030 texture=grass.png scale=2.5
box table1 x=5.8 y=2.9 sx=1.4 sy=0.8 sz=0.74 color=#8a6a48 texture=gravel.png scale=0.8
box cupboard x=-1.5 y=3.3 sx=0.6 sy=1.2 sz=1.9 color=#6a7a8a texture=grass.png scale=1.2
box table2 x=-0.6 y=-3.4 sx=1.6 sy=0.8 sz=0.74 color=#9a7a58 texture=gravel.png scale=0.8
coatstand coats x=6.4 y=-3.4 height=1.8
light ambient=0.6 directional=0.5 azimuth=200 elevation=50
