//! The speed controller as a transfer function and as the sampled difference
//! equation the `SpeedController` unit runs (thesis ch. 7.4, eq. 7.29-7.30).
