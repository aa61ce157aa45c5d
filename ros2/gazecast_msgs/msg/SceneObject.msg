# One object on the table, described by up to four key points.
int32 id
string label
uint8 keypoint_count     # 1..4
float64[12] keypoints    # keypoint_count points x (x, y, z) in the world frame, m; the rest zero
