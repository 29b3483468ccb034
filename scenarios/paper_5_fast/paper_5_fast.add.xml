<?xml version="1.0" encoding="UTF-8"?>
<!-- paper_5_fast: obstacles = one-cell blocks (5 m x 5 m filled polygons) on the 10x10 raster, raster cells (col,row) = (3,3), (5,3), (5,6), (3,6), (7,6) -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <poly id="barrier_1" type="barrier" shape="15.00,15.00 20.00,15.00 20.00,20.00 15.00,20.00 15.00,15.00" fill="1" color="red"/>
    <poly id="barrier_2" type="barrier" shape="25.00,15.00 30.00,15.00 30.00,20.00 25.00,20.00 25.00,15.00" fill="1" color="red"/>
    <poly id="barrier_3" type="barrier" shape="25.00,30.00 30.00,30.00 30.00,35.00 25.00,35.00 25.00,30.00" fill="1" color="red"/>
    <poly id="barrier_4" type="barrier" shape="15.00,30.00 20.00,30.00 20.00,35.00 15.00,35.00 15.00,30.00" fill="1" color="red"/>
    <poly id="barrier_5" type="barrier" shape="35.00,30.00 40.00,30.00 40.00,35.00 35.00,35.00 35.00,30.00" fill="1" color="red"/>
</additional>
