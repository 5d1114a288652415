# Robot -> HMI: a wrench to render on the operator's torso, expressed in the HMI frame
# (x forward, y left, z up), at the torso point.
StreamHeader header
bool valid
float64[3] force_n
float64[3] torque_nm
