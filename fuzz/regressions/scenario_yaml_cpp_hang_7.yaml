..ËÁöÄunfp per control tick

!# --- Control (D                    # ta" (System Dynamics)
    step_s: 0.1                       # one step per control tick

!# --- Control (step per control tick

!# --=- Control (Dampi•˜ßf Ose
? 