/**
 * The GeoServer / GeoTools side of tafbm: {@code tafbm:Morph}, a rendering transformation that draws each
 * building morphed between its detailed and generalized footprint at the scale of the map
 * ({@link org.tafbm.geotools.MorphProcess}), registered through {@link org.tafbm.geotools.TafbmProcessFactory}.
 * Installation and SLD examples: {@code docs/geoserver.md} at the project root.
 */
package org.tafbm.geotools;
