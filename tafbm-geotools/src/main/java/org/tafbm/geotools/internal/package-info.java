/**
 * The machinery behind {@code tafbm:Morph}: parameter checks, the streaming feature collection, the per-feature
 * morph with its fallbacks, the bounded plan cache, the local metric frame read from a geographic CRS (its math
 * is {@link org.tafbm.frame.LocalFrame}) and the query inversion. Not API: no stability promise.
 */
package org.tafbm.geotools.internal;
