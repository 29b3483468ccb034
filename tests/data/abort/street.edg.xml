<edges>
  <edge id="east" from="A" to="B" numLanes="1" speed="13.89" width="3.2"/>
  <edge id="west" from="B" to="A" numLanes="1" speed="13.89" width="3.2"/>
</edges>
