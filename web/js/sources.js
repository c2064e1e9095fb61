// The INS model's error sources as the library names them (`InsSource`),
// as a table's row labels and inside a sentence.

export const INS_SOURCES = [
  ['accelerometer_bias', 'Accelerometer bias', 'the accelerometer bias'],
  ['accelerometer_scale_factor', 'Accelerometer scale factor', 'the accelerometer scale factor'],
  ['accelerometer_misalignment', 'Accelerometer non-orthogonality', 'the accelerometer non-orthogonality'],
  ['angle_error', 'Angle-sensor error Δφ', 'the angle-sensor error'],
  ['gyro_bias', 'Gyro bias', 'the gyro bias'],
  ['gyro_scale_factor', 'Gyro scale factor', 'the gyro scale factor × rate'],
  ['gyro_misalignment', 'Gyro non-orthogonality', 'the gyro non-orthogonality'],
  ['initial', 'Initial errors as given (an alignment is in each source’s own row)', 'the initial errors'],
];

// Row labels by the library's name.
export const INS_SOURCE_LABELS = Object.fromEntries(INS_SOURCES.map(([k, label]) => [k, label]));

// Sentence words by the library's name.
export const INS_SOURCE_WORDS = Object.fromEntries(INS_SOURCES.map(([k, , words]) => [k, words]));
