<PickedPoints>
 <point x="1" y="nan" z="3" name="nose_tip"/>
</PickedPoints>
