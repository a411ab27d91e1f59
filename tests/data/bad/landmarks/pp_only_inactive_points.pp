<!DOCTYPE PickedPoints>
<PickedPoints>
 <point x="0" y="0" z="0" active="0" name="nose_tip"/>
</PickedPoints>
