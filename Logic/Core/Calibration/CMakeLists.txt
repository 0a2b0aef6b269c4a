# emtrust_calibration: hand-eye co-calibration of the optical and EM trackers.
