/**
 * The machinery behind {@code tafbm:Morph}: parameter checks, the streaming feature collection, the per-feature
 * morph with its fallbacks, the bounded plan cache, the local metric frame for geographic data and the query
 * inversion. Not API: no stability promise.
 */
package org.tafbm.geotools.internal;
