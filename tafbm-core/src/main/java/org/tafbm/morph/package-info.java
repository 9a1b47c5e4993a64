/**
 * Morphing one building footprint into another: the {@link org.tafbm.morph.MorphStrategy} interface, TAFBM
 * ({@link org.tafbm.morph.TafbmMorpher}) and the linear vertex interpolation baseline
 * ({@link org.tafbm.morph.LinearMorpher}), their immutable plans and results.
 */
package org.tafbm.morph;
