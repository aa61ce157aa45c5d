# Both hands' joints: left hand then right hand, 21 MediaPipe joints x (x, y, z) each, m.
float64[126] joints
