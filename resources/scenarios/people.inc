# The four test subjects of the experiments (the papers used four people). Two public-domain
# face photos (resources/faces/), the other two subjects wear them mirrored and tinted.
appearance subject0 height=1.68 width=0.95 face=astronaut_face.png hair=#8a6535 shirt=#d06a28 shirt_pattern=plain pants=#1e2a4a shoes=#202020
appearance subject1 height=1.60 width=1.0 face=grace_hopper_face.png hair=#cfcfcf shirt=#1d2745 shirt2=#e8e8e8 shirt_pattern=stripes shirt_scale=0.12 pants=#3a3a3a shoes=#101010
appearance subject2 height=1.88 width=1.1 face=astronaut_face.png flip=yes tint=#b08a70 hair=#141010 shirt=#2f6a35 shirt2=#d8d0b0 shirt_pattern=checks shirt_scale=0.1 pants=#b8a888 shoes=#3a2a1a
appearance subject3 height=1.78 width=1.0 face=grace_hopper_face.png flip=yes tint=#f0d8c0 hair=#3a2414 shirt=#a02428 shirt2=#f0f0f0 shirt_pattern=stripes shirt_scale=0.07 pants=#35507a shoes=#151515
# Clothes only, to dress another person like subject k (face-person variant): ownK leaves the
# person as they are, sameK puts on subject k's clothes.
appearance own0
appearance own1
appearance own2
appearance own3
appearance same0 shirt=#d06a28 shirt_pattern=plain pants=#1e2a4a
appearance same1 shirt=#1d2745 shirt2=#e8e8e8 shirt_pattern=stripes shirt_scale=0.12 pants=#3a3a3a
appearance same2 shirt=#2f6a35 shirt2=#d8d0b0 shirt_pattern=checks shirt_scale=0.1 pants=#b8a888
appearance same3 shirt=#a02428 shirt2=#f0f0f0 shirt_pattern=stripes shirt_scale=0.07 pants=#35507a
# Faces and clothes swapped, to check that a figure does not rest on who wears what (Tables
# I/II: --set dress=swap): swapK gives subject K the face of subject K+1 (photo, mirroring,
# tint, hair) and the clothes of subject K+2 (mod 4), keeping K's height and build.
appearance swap0 face=grace_hopper_face.png flip=no tint=#ffffff hair=#cfcfcf shirt=#2f6a35 shirt2=#d8d0b0 shirt_pattern=checks shirt_scale=0.1 pants=#b8a888 shoes=#3a2a1a
appearance swap1 face=astronaut_face.png flip=yes tint=#b08a70 hair=#141010 shirt=#a02428 shirt2=#f0f0f0 shirt_pattern=stripes shirt_scale=0.07 pants=#35507a shoes=#151515
appearance swap2 face=grace_hopper_face.png flip=yes tint=#f0d8c0 hair=#3a2414 shirt=#d06a28 shirt_pattern=plain pants=#1e2a4a shoes=#202020
appearance swap3 face=astronaut_face.png flip=no tint=#ffffff hair=#8a6535 shirt=#1d2745 shirt2=#e8e8e8 shirt_pattern=stripes shirt_scale=0.12 pants=#3a3a3a shoes=#101010
