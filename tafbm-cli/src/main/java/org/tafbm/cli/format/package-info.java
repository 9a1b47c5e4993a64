/**
 * Reading and writing footprint layers for the command line: CSV with WKT, GeoJSON and GeoPackage, with the
 * coordinate reference system carried through. Part of the application, not an API: no stability promise.
 */
package org.tafbm.cli.format;
